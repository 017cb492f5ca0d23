#pragma once
// When a run writes its outputs: at k TimeOut (and k TimeOutExtra) exactly, computed from k, not
// accumulated, and at TimeMax. Shared by the DEM and the fluid run loops; the solvers shorten the
// step before an output time so the state is written at it exactly.
#include <algorithm>
#include <cstdint>
#include <limits>

namespace blocksph::solver {

class OutputSchedule {
  public:
    /// timeOutExtra <= 0: no extra outputs.
    OutputSchedule(double timeOut, double timeMax, double timeOutExtra = -1)
        : out_(timeOut),
          max_(timeMax),
          extra_(timeOutExtra > 0 ? timeOutExtra : std::numeric_limits<double>::infinity()),
          eps_(kRelativeTolerance * timeOut) {}

    bool finished(double t) const { return t >= max_ - eps_; }
    /// The time the next step must not pass.
    double nextStop() const { return std::min(mainTime(), extraTime()); }

    struct Reached {
        bool main = false;
        bool extra = false;
    };
    /// After a step ending at t: which outputs are due; advances past t.
    Reached reached(double t) {
        const Reached r{t >= mainTime() - eps_, t >= extraTime() - eps_};
        while (static_cast<double>(nextMain_) * out_ <= t + eps_)
            ++nextMain_;
        while (static_cast<double>(nextExtra_) * extra_ <= t + eps_)
            ++nextExtra_;
        return r;
    }

  private:
    /// Output times within this fraction of TimeOut count as reached (round-off of t).
    static constexpr double kRelativeTolerance = 1e-9;
    double mainTime() const { return std::min(static_cast<double>(nextMain_) * out_, max_); }
    double extraTime() const { return static_cast<double>(nextExtra_) * extra_; }

    double out_, max_, extra_, eps_;
    std::int64_t nextMain_ = 1, nextExtra_ = 1;
};

}  // namespace blocksph::solver
