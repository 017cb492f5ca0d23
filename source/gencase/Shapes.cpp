#include "gencase/Shapes.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "casedef/CaseDef.h"

namespace blocksph::gencase {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// Two face normals closer than this (1 - cos) count as the same direction (coplanar STL
/// triangles must not weigh a flat face twice in a bisector).
constexpr double kSameDirection = 1e-6;
/// Segments of the outlines exported for curved shapes.
constexpr int kOutlineSegments = 48;
/// Ray direction for the parity test of closed meshes: deliberately not aligned with any axis or
/// lattice diagonal so that rays through lattice nodes do not graze mesh edges.
const Vec3 kRayDirection = Vec3(0.8123456, 0.4567891, 0.3620417).normalized();

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

double distanceToSegment2(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                          const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

/// Even-odd point-in-polygon test in 2D (half-open crossing rule, robust at vertices).
bool insidePolygon2(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q) {
    bool inside = false;
    const std::size_t n = poly.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const auto& a = poly[i];
        const auto& b = poly[j];
        if ((a.y() > q.y()) != (b.y() > q.y())) {
            const double x = a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
            if (x > q.x()) {
                inside = !inside;
            }
        }
    }
    return inside;
}

/// Collects the faces within tol of the nearest one (only the nearest beyond farLimit). Only
/// drawn faces count (the open top of a tank, a masked cap give no normal); a point near
/// undrawn faces only falls back to all faces.
template <typename DistanceFn, typename NormalFn, typename DrawnFn>
void collectNearFaces(int faceCount, DistanceFn distance, NormalFn normal, DrawnFn drawn,
                      double tol, double farLimit, FaceNormals& out) {
    for (int pass = 0; pass < 2; ++pass) {
        const bool drawnOnly = pass == 0;
        double dmin = std::numeric_limits<double>::infinity();
        int nearest = -1;
        for (int f = 0; f < faceCount; ++f) {
            if (drawnOnly && !drawn(f)) {
                continue;
            }
            const double d = distance(f);
            if (d < dmin) {
                dmin = d;
                nearest = f;
            }
        }
        if (nearest < 0) {
            continue;
        }
        if (dmin > farLimit) {
            out.add(normal(nearest));
            return;
        }
        for (int f = 0; f < faceCount; ++f) {
            if ((!drawnOnly || drawn(f)) && distance(f) <= dmin + tol) {
                out.add(normal(f));
            }
        }
        return;
    }
}

}  // namespace

// ---- FaceNormals --------------------------------------------------------------------------------

void FaceNormals::add(const Vec3& n) {
    if (!(n.squaredNorm() > 0)) {
        return;
    }
    for (int i = 0; i < count; ++i) {
        if (1.0 - normal[i].dot(n) < kSameDirection) {
            return;
        }
    }
    if (count < kMax) {
        normal[count++] = n;
    }
}

Vec3 FaceNormals::bisector() const {
    Vec3 sum = Vec3::Zero();
    for (int i = 0; i < count; ++i) {
        sum += normal[i];
    }
    const double len = sum.norm();
    return len > 0 ? Vec3(sum / len) : Vec3::Zero();
}

// ---- axis-aligned box ---------------------------------------------------------------------------

namespace {

/// Box faces in casedef::BoxFace bit order: x-, x+, y-, y+, z-, z+.
class AxisBox final : public Shape {
  public:
    AxisBox(const Vec3& lo, const Vec3& hi, unsigned faces, bool is2D, double posy, bool faceListed)
        : lo_(lo), hi_(hi), faces_(faces), is2D_(is2D), posy_(posy), faceListed_(faceListed) {}

    void bounds(Vec3& lo, Vec3& hi) const override {
        lo = lo_;
        hi = hi_;
    }
    double signedDistance(const Vec3& p) const override {
        double outside2 = 0, inside = -std::numeric_limits<double>::infinity();
        for (int a = 0; a < 3; ++a) {
            if (a == 1 && is2D_) {
                continue;
            }
            const double d = std::max(lo_[a] - p[a], p[a] - hi_[a]);
            inside = std::max(inside, d);
            if (d > 0) {
                outside2 += d * d;
            }
        }
        return outside2 > 0 ? std::sqrt(outside2) : inside;
    }
    bool onDrawnFace(const Vec3& p, double s, double halfBand) const override {
        for (int f = 0; f < 6; ++f) {
            if ((faces_ & (1u << f)) && exists(f) && inFaceBand(faceDistance(p, f), s, halfBand)) {
                return true;
            }
        }
        return false;
    }
    void nearFaces(const Vec3& p, double tol, double farLimit, FaceNormals& out) const override {
        collectNearFaces(
            6, [&](int f) { return exists(f) ? faceDistance(p, f) : kNoFace; },
            [&](int f) { return faceNormal(f); }, [&](int f) { return (faces_ & (1u << f)) != 0; },
            tol, farLimit, out);
    }
    DefaultSide defaultSide() const override {
        // An open container (bottom drawn, top not: a tank) holds its open space inside; any
        // other face-listed box (a building standing on the floor) outside. doc "Orientation".
        const bool container = (faces_ & casedef::kFaceBottom) && !(faces_ & casedef::kFaceTop);
        return faceListed_ && container ? DefaultSide::Inward : DefaultSide::Outward;
    }
    void outline(SurfaceMesh& m, int mk) const override {
        const int base = static_cast<int>(m.points.size());
        if (is2D_) {
            m.points.emplace_back(lo_.x(), posy_, lo_.z());
            m.points.emplace_back(hi_.x(), posy_, lo_.z());
            m.points.emplace_back(hi_.x(), posy_, hi_.z());
            m.points.emplace_back(lo_.x(), posy_, hi_.z());
            for (int e = 0; e < 4; ++e) {
                m.lines.push_back({base + e, base + (e + 1) % 4});
                m.mk.push_back(mk);
            }
            return;
        }
        for (int c = 0; c < 8; ++c) {
            m.points.emplace_back(c & 1 ? hi_.x() : lo_.x(), c & 2 ? hi_.y() : lo_.y(),
                                  c & 4 ? hi_.z() : lo_.z());
        }
        // Two triangles per face, corners by bit index (x = 1, y = 2, z = 4).
        static const int kQuads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                         {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
        for (const auto& q : kQuads) {
            m.triangles.push_back({base + q[0], base + q[1], base + q[2]});
            m.triangles.push_back({base + q[0], base + q[2], base + q[3]});
            m.mk.push_back(mk);
            m.mk.push_back(mk);
        }
    }

  private:
    static constexpr double kNoFace = std::numeric_limits<double>::infinity();
    bool exists(int f) const { return !(is2D_ && f / 2 == 1); }
    Vec3 faceNormal(int f) const {
        Vec3 n = Vec3::Zero();
        n[f / 2] = (f % 2) ? 1.0 : -1.0;
        return n;
    }
    /// Distance from p to the face rectangle f.
    double faceDistance(const Vec3& p, int f) const {
        const int axis = f / 2;
        const double plane = (f % 2) ? hi_[axis] : lo_[axis];
        double d2 = (p[axis] - plane) * (p[axis] - plane);
        for (int b = 0; b < 3; ++b) {
            if (b == axis || (b == 1 && is2D_)) {
                continue;
            }
            const double e = std::max({lo_[b] - p[b], 0.0, p[b] - hi_[b]});
            d2 += e * e;
        }
        return std::sqrt(d2);
    }

    Vec3 lo_, hi_;
    unsigned faces_;
    bool is2D_;
    double posy_;
    bool faceListed_;
};

// ---- 2D segment set -----------------------------------------------------------------------------

class SegmentShape final : public Shape {
  public:
    SegmentShape(std::vector<Segment2D> segments, double posy, DefaultSide side)
        : seg_(std::move(segments)), posy_(posy), side_(side) {}

    void bounds(Vec3& lo, Vec3& hi) const override {
        lo = Vec3(std::numeric_limits<double>::infinity(), posy_,
                  std::numeric_limits<double>::infinity());
        hi = Vec3(-std::numeric_limits<double>::infinity(), posy_,
                  -std::numeric_limits<double>::infinity());
        for (const auto& s : seg_) {
            for (const auto& v : {s.a, s.b}) {
                lo.x() = std::min(lo.x(), v.x());
                lo.z() = std::min(lo.z(), v.y());
                hi.x() = std::max(hi.x(), v.x());
                hi.z() = std::max(hi.z(), v.y());
            }
        }
    }
    double signedDistance(const Vec3& p) const override {
        const Eigen::Vector2d q(p.x(), p.z());
        double dmin = std::numeric_limits<double>::infinity();
        bool inside = false;
        for (const auto& s : seg_) {
            dmin = std::min(dmin, distanceToSegment2(q, s.a, s.b));
            if ((s.a.y() > q.y()) != (s.b.y() > q.y())) {
                const double x =
                    s.a.x() + (q.y() - s.a.y()) * (s.b.x() - s.a.x()) / (s.b.y() - s.a.y());
                if (x > q.x()) {
                    inside = !inside;
                }
            }
        }
        return inside ? -dmin : dmin;
    }
    bool onDrawnFace(const Vec3& p, double s, double halfBand) const override {
        const Eigen::Vector2d q(p.x(), p.z());
        for (const auto& sg : seg_) {
            if (sg.drawn && inFaceBand(distanceToSegment2(q, sg.a, sg.b), s, halfBand)) {
                return true;
            }
        }
        return false;
    }
    void nearFaces(const Vec3& p, double tol, double farLimit, FaceNormals& out) const override {
        const Eigen::Vector2d q(p.x(), p.z());
        collectNearFaces(
            static_cast<int>(seg_.size()),
            [&](int f) { return distanceToSegment2(q, seg_[f].a, seg_[f].b); },
            [&](int f) { return Vec3(seg_[f].normal.x(), 0, seg_[f].normal.y()); },
            [&](int f) { return seg_[f].drawn; }, tol, farLimit, out);
    }
    DefaultSide defaultSide() const override { return side_; }
    void outline(SurfaceMesh& m, int mk) const override {
        for (const auto& s : seg_) {
            const int base = static_cast<int>(m.points.size());
            m.points.emplace_back(s.a.x(), posy_, s.a.y());
            m.points.emplace_back(s.b.x(), posy_, s.b.y());
            m.lines.push_back({base, base + 1});
            m.mk.push_back(mk);
        }
    }

  private:
    std::vector<Segment2D> seg_;
    double posy_;
    DefaultSide side_;
};

// ---- 3D planar-face mesh ------------------------------------------------------------------------

struct MeshFace {
    std::vector<Vec3> points;
    Vec3 normal = Vec3::Zero();
    int dropAxis = 2;  ///< axis dropped for the 2D point-in-polygon test
    std::vector<Eigen::Vector2d> projected;
    Vec3 lo, hi;  ///< bounds
    bool drawn = true;
};

class MeshShape final : public Shape {
  public:
    MeshShape(std::vector<Face3D> faces, bool closed, DefaultSide side)
        : closed_(closed), side_(side) {
        double volume6 = 0;
        for (auto& f : faces) {
            MeshFace mf;
            mf.points = std::move(f.points);
            mf.drawn = f.drawn;
            Vec3 area2 = Vec3::Zero();  // Newell: twice the vector area
            for (std::size_t i = 0; i < mf.points.size(); ++i) {
                area2 += mf.points[i].cross(mf.points[(i + 1) % mf.points.size()]);
            }
            if (!(area2.norm() > 0)) {
                continue;  // degenerate face: contributes nothing
            }
            volume6 += mf.points[0].dot(area2);
            mf.normal = area2.normalized();
            mf.normal.cwiseAbs().maxCoeff(&mf.dropAxis);
            mf.lo = mf.hi = mf.points[0];
            for (const auto& v : mf.points) {
                mf.lo = mf.lo.cwiseMin(v);
                mf.hi = mf.hi.cwiseMax(v);
                mf.projected.push_back(project(v, mf.dropAxis));
            }
            faces_.push_back(std::move(mf));
        }
        if (closed_ && volume6 < 0) {
            for (auto& f : faces_) {
                f.normal = -f.normal;
            }
        }
        lo_ = Vec3::Constant(std::numeric_limits<double>::infinity());
        hi_ = -lo_;
        for (const auto& f : faces_) {
            lo_ = lo_.cwiseMin(f.lo);
            hi_ = hi_.cwiseMax(f.hi);
        }
    }

    bool valid() const { return !faces_.empty(); }
    void bounds(Vec3& lo, Vec3& hi) const override {
        lo = lo_;
        hi = hi_;
    }
    double signedDistance(const Vec3& p) const override {
        double dmin = std::numeric_limits<double>::infinity();
        int nearest = 0;
        for (std::size_t f = 0; f < faces_.size(); ++f) {
            const auto& mf = faces_[f];
            const Vec3 excess = (mf.lo - p).cwiseMax(p - mf.hi).cwiseMax(0.0);
            if (excess.squaredNorm() >= dmin * dmin) {
                continue;  // bounding box already farther than the best face
            }
            const double d = faceDistance(p, mf);
            if (d < dmin) {
                dmin = d;
                nearest = static_cast<int>(f);
            }
        }
        if (closed_) {
            return insideByParity(p) ? -dmin : dmin;
        }
        // One open face: the side by the plane (the node's side of the face).
        const auto& mf = faces_[nearest];
        return mf.normal.dot(p - mf.points[0]) < 0 ? -dmin : dmin;
    }
    bool onDrawnFace(const Vec3& p, double s, double halfBand) const override {
        for (const auto& mf : faces_) {
            if (!mf.drawn) {
                continue;
            }
            const Vec3 excess = (mf.lo - p).cwiseMax(p - mf.hi).cwiseMax(0.0);
            if (excess.norm() > halfBand) {
                continue;
            }
            if (inFaceBand(faceDistance(p, mf), s, halfBand)) {
                return true;
            }
        }
        return false;
    }
    void nearFaces(const Vec3& p, double tol, double farLimit, FaceNormals& out) const override {
        collectNearFaces(
            static_cast<int>(faces_.size()), [&](int f) { return faceDistance(p, faces_[f]); },
            [&](int f) { return faces_[f].normal; }, [&](int f) { return faces_[f].drawn; }, tol,
            farLimit, out);
    }
    bool hasInterior() const override { return closed_; }
    DefaultSide defaultSide() const override { return side_; }
    void outline(SurfaceMesh& m, int mk) const override {
        for (const auto& f : faces_) {
            const int base = static_cast<int>(m.points.size());
            for (const auto& v : f.points) {
                m.points.push_back(v);
            }
            for (std::size_t i = 1; i + 1 < f.points.size(); ++i) {
                m.triangles.push_back(
                    {base, base + static_cast<int>(i), base + static_cast<int>(i) + 1});
                m.mk.push_back(mk);
            }
        }
    }

  private:
    static Eigen::Vector2d project(const Vec3& v, int drop) {
        return drop == 0   ? Eigen::Vector2d(v.y(), v.z())
               : drop == 1 ? Eigen::Vector2d(v.z(), v.x())
                           : Eigen::Vector2d(v.x(), v.y());
    }
    static double faceDistance(const Vec3& p, const MeshFace& f) {
        const double plane = f.normal.dot(p - f.points[0]);
        const Vec3 q = p - plane * f.normal;
        if (insidePolygon2(f.projected, project(q, f.dropAxis))) {
            return std::abs(plane);
        }
        double d = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < f.points.size(); ++i) {
            d = std::min(d, distanceToSegment(p, f.points[i], f.points[(i + 1) % f.points.size()]));
        }
        return d;
    }
    bool insideByParity(const Vec3& p) const {
        bool inside = false;
        for (const auto& f : faces_) {
            const double denom = f.normal.dot(kRayDirection);
            if (std::abs(denom) < 1e-14) {
                continue;
            }
            const double t = f.normal.dot(f.points[0] - p) / denom;
            if (t <= 0) {
                continue;
            }
            const Vec3 x = p + t * kRayDirection;
            if (insidePolygon2(f.projected, project(x, f.dropAxis))) {
                inside = !inside;
            }
        }
        return inside;
    }

    std::vector<MeshFace> faces_;
    bool closed_;
    DefaultSide side_;
    Vec3 lo_, hi_;
};

// ---- curved shapes ------------------------------------------------------------------------------

class Sphere final : public Shape {
  public:
    Sphere(const Vec3& c, double r) : c_(c), r_(r) {}
    void bounds(Vec3& lo, Vec3& hi) const override {
        lo = c_.array() - r_;
        hi = c_.array() + r_;
    }
    double signedDistance(const Vec3& p) const override { return (p - c_).norm() - r_; }
    bool onDrawnFace(const Vec3&, double, double) const override { return true; }
    void nearFaces(const Vec3& p, double, double, FaceNormals& out) const override {
        const Vec3 d = p - c_;
        out.add(d.norm() > 0 ? Vec3(d.normalized()) : Vec3(0, 0, 1));
    }
    void outline(SurfaceMesh& m, int mk) const override {
        const int rings = kOutlineSegments / 4, sectors = kOutlineSegments / 2;
        const int base = static_cast<int>(m.points.size());
        for (int i = 0; i <= rings; ++i) {
            const double th = kPi * i / rings;
            for (int j = 0; j < sectors; ++j) {
                const double ph = 2 * kPi * j / sectors;
                m.points.push_back(c_ + r_ * Vec3(std::sin(th) * std::cos(ph),
                                                  std::sin(th) * std::sin(ph), std::cos(th)));
            }
        }
        for (int i = 0; i < rings; ++i) {
            for (int j = 0; j < sectors; ++j) {
                const int a = base + i * sectors + j, b = base + i * sectors + (j + 1) % sectors;
                m.triangles.push_back({a, a + sectors, b + sectors});
                m.triangles.push_back({a, b + sectors, b});
                m.mk.push_back(mk);
                m.mk.push_back(mk);
            }
        }
    }

  private:
    Vec3 c_;
    double r_;
};

class Circle2D final : public Shape {
  public:
    Circle2D(double cx, double cz, double r, double posy, DefaultSide side)
        : c_(cx, cz), r_(r), posy_(posy), side_(side) {}
    void bounds(Vec3& lo, Vec3& hi) const override {
        lo = Vec3(c_.x() - r_, posy_, c_.y() - r_);
        hi = Vec3(c_.x() + r_, posy_, c_.y() + r_);
    }
    double signedDistance(const Vec3& p) const override {
        return (Eigen::Vector2d(p.x(), p.z()) - c_).norm() - r_;
    }
    bool onDrawnFace(const Vec3&, double, double) const override { return true; }
    void nearFaces(const Vec3& p, double, double, FaceNormals& out) const override {
        const Eigen::Vector2d d = Eigen::Vector2d(p.x(), p.z()) - c_;
        out.add(d.norm() > 0 ? Vec3(d.x() / d.norm(), 0, d.y() / d.norm()) : Vec3(0, 0, 1));
    }
    DefaultSide defaultSide() const override { return side_; }
    void outline(SurfaceMesh& m, int mk) const override {
        const int base = static_cast<int>(m.points.size());
        for (int i = 0; i < kOutlineSegments; ++i) {
            const double a = 2 * kPi * i / kOutlineSegments;
            m.points.emplace_back(c_.x() + r_ * std::cos(a), posy_, c_.y() + r_ * std::sin(a));
            m.lines.push_back({base + i, base + (i + 1) % kOutlineSegments});
            m.mk.push_back(mk);
        }
    }

  private:
    Eigen::Vector2d c_;
    double r_, posy_;
    DefaultSide side_;
};

/// Faces: 0 = side, 1 = cap at p1, 2 = cap at p2.
class Cylinder final : public Shape {
  public:
    Cylinder(const Vec3& p1, const Vec3& p2, double r, std::array<bool, 2> caps)
        : p1_(p1), p2_(p2), r_(r), caps_(caps) {
        len_ = (p2 - p1).norm();
        axis_ = (p2 - p1) / len_;
    }
    void bounds(Vec3& lo, Vec3& hi) const override {
        lo = p1_.cwiseMin(p2_).array() - r_;
        hi = p1_.cwiseMax(p2_).array() + r_;
    }
    double signedDistance(const Vec3& p) const override {
        double t, r;
        local(p, t, r);
        const double dSide = r - r_, dAxial = std::max(-t, t - len_);
        if (dSide <= 0 && dAxial <= 0) {
            return std::max(dSide, dAxial);
        }
        const double a = std::max(dSide, 0.0), b = std::max(dAxial, 0.0);
        return std::sqrt(a * a + b * b);
    }
    bool onDrawnFace(const Vec3& p, double s, double halfBand) const override {
        double t, r;
        local(p, t, r);
        for (int f = 0; f < 3; ++f) {
            if ((f == 0 || caps_[f - 1]) && inFaceBand(faceDistance(t, r, f), s, halfBand)) {
                return true;
            }
        }
        return false;
    }
    void nearFaces(const Vec3& p, double tol, double farLimit, FaceNormals& out) const override {
        double t, r;
        const Vec3 radial = local(p, t, r);
        collectNearFaces(
            3, [&](int f) { return faceDistance(t, r, f); },
            [&](int f) -> Vec3 {
                if (f == 1) {
                    return -axis_;
                }
                if (f == 2) {
                    return axis_;
                }
                return r > 0 ? Vec3(radial / r) : Vec3(axis_.unitOrthogonal());
            },
            [&](int f) { return f == 0 || caps_[f - 1]; }, tol, farLimit, out);
    }
    DefaultSide defaultSide() const override { return DefaultSide::Inward; }  // a ring / pipe
    void outline(SurfaceMesh& m, int mk) const override {
        const Vec3 u = axis_.unitOrthogonal(), v = axis_.cross(u);
        const int base = static_cast<int>(m.points.size());
        for (int i = 0; i < kOutlineSegments; ++i) {
            const double a = 2 * kPi * i / kOutlineSegments;
            const Vec3 off = r_ * (std::cos(a) * u + std::sin(a) * v);
            m.points.push_back(p1_ + off);
            m.points.push_back(p2_ + off);
        }
        m.points.push_back(p1_);
        m.points.push_back(p2_);
        const int c1 = base + 2 * kOutlineSegments, c2 = c1 + 1;
        for (int i = 0; i < kOutlineSegments; ++i) {
            const int a1 = base + 2 * i, a2 = a1 + 1;
            const int b1 = base + 2 * ((i + 1) % kOutlineSegments), b2 = b1 + 1;
            m.triangles.push_back({a1, b1, b2});
            m.triangles.push_back({a1, b2, a2});
            m.triangles.push_back({c1, b1, a1});
            m.triangles.push_back({c2, a2, b2});
            for (int k = 0; k < 4; ++k) {
                m.mk.push_back(mk);
            }
        }
    }

  private:
    Vec3 local(const Vec3& p, double& t, double& r) const {
        const Vec3 d = p - p1_;
        t = d.dot(axis_);
        const Vec3 radial = d - t * axis_;
        r = radial.norm();
        return radial;
    }
    double faceDistance(double t, double r, int f) const {
        if (f == 0) {
            const double e = std::max({-t, 0.0, t - len_});
            return std::hypot(r - r_, e);
        }
        const double e = std::max(r - r_, 0.0);
        return std::hypot(f == 1 ? t : t - len_, e);
    }

    Vec3 p1_, p2_, axis_;
    double r_, len_ = 0;
    std::array<bool, 2> caps_;
};

}  // namespace

std::unique_ptr<Shape> makeAxisBox(const Vec3& lo, const Vec3& hi, unsigned faces, bool is2D,
                                   double posy, bool faceListed) {
    return std::make_unique<AxisBox>(lo, hi, faces, is2D, posy, faceListed);
}

std::vector<Segment2D> polygonSegments(const std::vector<Eigen::Vector2d>& points,
                                       const std::vector<bool>& edgeDrawn) {
    double area2 = 0;
    const std::size_t n = points.size();
    for (std::size_t i = 0; i < n; ++i) {
        const auto& a = points[i];
        const auto& b = points[(i + 1) % n];
        area2 += a.x() * b.y() - b.x() * a.y();
    }
    // Counter-clockwise in (x, z): the outward normal of edge a->b is (dz, -dx).
    const double orientation = area2 >= 0 ? 1.0 : -1.0;
    std::vector<Segment2D> segs;
    for (std::size_t i = 0; i < n; ++i) {
        Segment2D s;
        s.a = points[i];
        s.b = points[(i + 1) % n];
        const Eigen::Vector2d d = s.b - s.a;
        if (!(d.norm() > 0)) {
            continue;
        }
        s.normal = orientation * Eigen::Vector2d(d.y(), -d.x()) / d.norm();
        s.drawn = i < edgeDrawn.size() ? edgeDrawn[i] : true;
        segs.push_back(s);
    }
    return segs;
}

std::unique_ptr<Shape> makeSegmentShape(std::vector<Segment2D> segments, double posy,
                                        DefaultSide side) {
    if (segments.empty()) {
        return nullptr;
    }
    return std::make_unique<SegmentShape>(std::move(segments), posy, side);
}

std::unique_ptr<Shape> makeMeshShape(std::vector<Face3D> faces, bool closed, DefaultSide side) {
    auto mesh = std::make_unique<MeshShape>(std::move(faces), closed, side);
    if (!mesh->valid()) {
        return nullptr;
    }
    return mesh;
}

std::unique_ptr<Shape> makeSphere(const Vec3& center, double radius) {
    return std::make_unique<Sphere>(center, radius);
}

std::unique_ptr<Shape> makeCircle2D(double cx, double cz, double radius, double posy,
                                    DefaultSide side) {
    return std::make_unique<Circle2D>(cx, cz, radius, posy, side);
}

std::unique_ptr<Shape> makeCylinder(const Vec3& p1, const Vec3& p2, double radius,
                                    std::array<bool, 2> capDrawn) {
    return std::make_unique<Cylinder>(p1, p2, radius, capDrawn);
}

}  // namespace blocksph::gencase
