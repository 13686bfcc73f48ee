// The four forms of scenario expectations over predicates: eventually, always, never, and within
// a deadline (after each rising edge of a trigger), each in a window of simulated time. A broken
// expectation says when, and the values that broke it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scenario.pb.h"
#include "scenarios/expectations/predicate.h"

namespace susano::scenarios {

/// Why an expectation failed.
struct ExpectationFailure {
  int index = 0;        // 0-based position in the file
  std::string name;     // the file's name, or the expectation written out
  int line = 0;         // 1-based line of the `expect` (0: not known)
  double time = 0.0;    // [s] simulated time at which it broke (or was judged)
  std::string message;  // what broke it, with the values
};

class Expectation {
 public:
  enum class State { kPending, kPassed, kFailed };

  /// From a checked file's expectation; `index` and `line` only name it in failures.
  Expectation(const susano::scenario::Expectation& expectation, int index, int line);

  /// Called once per tick, in order.
  void update(const TickView& view);
  /// Judges what is still open when the run ends at the view's tick.
  void finish(const TickView& view);

  State state() const { return state_; }
  /// Nothing later can change the verdict.
  bool decided() const { return state_ != State::kPending; }
  const std::optional<ExpectationFailure>& failure() const { return failure_; }
  const std::string& name() const { return name_; }

 private:
  enum class Form { kEventually, kAlways, kNever, kWithin };

  void fail(const TickView& view, const std::string& what);

  Form form_;
  std::unique_ptr<Predicate> predicate_;
  std::unique_ptr<Predicate> after_;  // may be null
  double from_ = 0.0;                 // [s]
  std::optional<double> until_;       // [s]
  double deadline_ = 0.0;             // [s] within: the deadline's length
  int index_;
  int line_;
  std::string name_;
  std::string text_;  // the expectation written out

  State state_ = State::kPending;
  std::optional<ExpectationFailure> failure_;
  std::optional<double> opened_;       // [s] the window opened (after the trigger, if any)
  bool trigger_was_ = false;           // the trigger's value at the last tick
  std::optional<double> obligation_;   // within: [s] the earliest trigger not yet answered
  bool obligation_met_since_ = false;  // within: no trigger is open
  double last_time_ = 0.0;
};

}  // namespace susano::scenarios
