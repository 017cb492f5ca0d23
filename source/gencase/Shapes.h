#pragma once
// Geometric shapes evaluated on the lattice (doc/gencase.md "Shapes"). Every shape answers the
// same questions in the world frame: its signed distance s (negative inside), whether a node of
// the surface band lies on one of its drawn (unmasked) faces, and the outward normals of the faces
// near a point. One rule turns these into nodes for all shapes:
//   face node  : -dp/2 <= s < dp/2   (drawn in face mode when it lies on a drawn face)
//   solid node : s < -dp/2            (drawn in solid mode, shapes with an interior only)
#include <array>
#include <memory>
#include <vector>

#include "common/Vec.h"
#include "gencase/Generator.h"

namespace blocksph::gencase {

/// Faces within this distance (in dp) of the nearest face of a shape contribute to a node's
/// normal (bisector at edges and corners); see doc/gencase.md "Normals".
constexpr double kNormalFaceTolerance = 0.25;
/// Beyond this distance (in dp) from the surface only the nearest face gives the normal.
constexpr double kNormalFarLimit = 1.5;

/// A handful of unit normals, duplicates (same direction) merged.
struct FaceNormals {
    static constexpr int kMax = 8;
    std::array<Vec3, kMax> normal;
    int count = 0;
    void add(const Vec3& n);
    /// Normalised sum, or zero when empty.
    Vec3 bisector() const;
};

/// Which side a face-drawn shape's normals point to when the command says Auto and nothing
/// around the shape decides (doc/gencase.md "Orientation").
enum class DefaultSide { Outward, Inward };

class Shape {
  public:
    virtual ~Shape() = default;
    /// World axis-aligned bounds of the surface.
    virtual void bounds(Vec3& lo, Vec3& hi) const = 0;
    /// Signed distance (m) from p to the surface, negative inside.
    virtual double signedDistance(const Vec3& p) const = 0;
    /// For a node of the surface band (|s| within half a spacing of halfBand): does it lie in the
    /// band of a face that is drawn (not masked, listed in a box's face list)?
    virtual bool onDrawnFace(const Vec3& p, double s, double halfBand) const = 0;
    /// Outward normals of the faces within tol of the nearest face (only the nearest when that
    /// one is farther than farLimit).
    virtual void nearFaces(const Vec3& p, double tol, double farLimit, FaceNormals& out) const = 0;
    /// Shapes without an interior (a 3D planar polygon) draw face nodes only.
    virtual bool hasInterior() const { return true; }
    virtual DefaultSide defaultSide() const { return DefaultSide::Outward; }
    /// Appends the surface (2D: lines in the x-z plane at the case's y; 3D: triangles).
    virtual void outline(SurfaceMesh& mesh, int mk) const = 0;
};

/// Whether a node at signed distance s lies in the band of a face at unsigned distance dist,
/// using the same half-open rule as the face nodes.
inline bool inFaceBand(double dist, double s, double halfBand) {
    return s < 0 ? dist <= halfBand : dist < halfBand;
}

/// Axis-aligned box [lo, hi]. 2D: a rectangle in x-z; front/back faces do not exist.
/// faces: casedef::BoxFace bits of the drawn faces (kFaceAll for a solid box).
std::unique_ptr<Shape> makeAxisBox(const Vec3& lo, const Vec3& hi, unsigned faces, bool is2D,
                                   double posy, bool faceListed);

/// 2D: a set of segments in the x-z plane with outward normals; the interior is decided by
/// crossing parity, so the segments must close (a polygon, a cross-section of a closed mesh).
struct Segment2D {
    Eigen::Vector2d a, b;          ///< (x, z)
    Eigen::Vector2d normal{0, 0};  ///< outward unit normal
    bool drawn = true;
};
std::unique_ptr<Shape> makeSegmentShape(std::vector<Segment2D> segments, double posy,
                                        DefaultSide side = DefaultSide::Outward);
/// Closed polygon (x-z of the points) -> segments with outward normals (either vertex order).
/// drawnMask bit k-1 set = edge k drawn.
std::vector<Segment2D> polygonSegments(const std::vector<Eigen::Vector2d>& points,
                                       const std::vector<bool>& edgeDrawn);

/// 3D: planar polygon faces. closed = true: a closed surface, the interior by ray parity and the
/// normals oriented out of it (by the sign of the enclosed volume); closed = false: a single
/// open face, one layer, no interior (normal by the right-hand rule of the vertex order).
struct Face3D {
    std::vector<Vec3> points;
    bool drawn = true;
};
std::unique_ptr<Shape> makeMeshShape(std::vector<Face3D> faces, bool closed,
                                     DefaultSide side = DefaultSide::Outward);

std::unique_ptr<Shape> makeSphere(const Vec3& center, double radius);
/// 2D circle (disc or ring) in the x-z plane at the case's y.
std::unique_ptr<Shape> makeCircle2D(double cx, double cz, double radius, double posy,
                                    DefaultSide side);
/// 3D capped cylinder from p1 to p2; capDrawn[0] at p1, capDrawn[1] at p2.
std::unique_ptr<Shape> makeCylinder(const Vec3& p1, const Vec3& p2, double radius,
                                    std::array<bool, 2> capDrawn);

}  // namespace blocksph::gencase
