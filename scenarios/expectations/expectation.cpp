#include "scenarios/expectations/expectation.h"

#include <cstdio>

#include "scenarios/file/scenario_file.h"

namespace susano::scenarios {

namespace sp = susano::scenario;

namespace {

std::string seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f s", t);
  return text;
}

}  // namespace

Expectation::Expectation(const sp::Expectation& e, int index, int line)
    : index_(index), line_(line), text_(describe(e)) {
  switch (e.form_case()) {
    case sp::Expectation::kEventually:
      form_ = Form::kEventually;
      predicate_ = compile_predicate(e.eventually());
      break;
    case sp::Expectation::kAlways:
      form_ = Form::kAlways;
      predicate_ = compile_predicate(e.always());
      break;
    case sp::Expectation::kNever:
      form_ = Form::kNever;
      predicate_ = compile_predicate(e.never());
      break;
    case sp::Expectation::kWithin:
      form_ = Form::kWithin;
      predicate_ = compile_predicate(e.within().holds());
      deadline_ = e.within().seconds();
      break;
    default:
      throw std::invalid_argument("scenario expectation without a form (the file was not checked)");
  }
  if (e.has_after()) after_ = compile_predicate(e.after());
  from_ = e.from();
  if (e.has_until()) until_ = e.until();
  name_ = e.name().empty() ? text_ : e.name();
}

void Expectation::fail(const TickView& view, const std::string& what) {
  state_ = State::kFailed;
  ExpectationFailure f;
  f.index = index_;
  f.name = name_;
  f.line = line_;
  f.time = view.tick.time;
  f.message = what;
  failure_ = std::move(f);
}

void Expectation::update(const TickView& view) {
  // Every predicate sees every tick, decided or not, so that stateful ones stay right.
  const bool holds = predicate_->evaluate(view);
  const bool trigger = after_ ? after_->evaluate(view) : true;
  const bool rising = trigger && !trigger_was_;
  trigger_was_ = trigger;
  const double t = view.tick.time;
  last_time_ = t;
  if (decided()) return;

  const bool in_window = t >= from_ && (!until_ || t <= *until_);
  const bool past = until_ && t > *until_;

  if (form_ == Form::kWithin) {
    if (!after_) {
      if (!opened_ && t >= from_) opened_ = t;
      if (!opened_) return;
      if (holds) {
        state_ = State::kPassed;
      } else if (t > *opened_ + deadline_) {
        fail(view, "not true within " + seconds(deadline_) + " of " + seconds(*opened_) + ": at " +
                       seconds(t) + " " + predicate_->explain(view));
      }
      return;
    }
    if (rising && in_window && !obligation_) obligation_ = t;
    if (obligation_ && holds) obligation_.reset();
    if (obligation_ && t > *obligation_ + deadline_) {
      fail(view, "the trigger held at " + seconds(*obligation_) + ", but the condition did not " +
                     "within " + seconds(deadline_) + ": at " + seconds(t) + " " +
                     predicate_->explain(view));
      return;
    }
    if (past && !obligation_) state_ = State::kPassed;
    return;
  }

  if (!opened_ && in_window && trigger) opened_ = t;
  if (opened_ && in_window) {
    switch (form_) {
      case Form::kEventually:
        if (holds) state_ = State::kPassed;
        break;
      case Form::kAlways:
        if (!holds) fail(view, "false at " + seconds(t) + ": " + predicate_->explain(view));
        break;
      case Form::kNever:
        if (holds) fail(view, "true at " + seconds(t) + ": " + predicate_->explain(view));
        break;
      case Form::kWithin:
        break;
    }
  }
  if (past && !decided()) finish(view);
}

void Expectation::finish(const TickView& view) {
  if (decided()) return;
  const double t = view.tick.time;
  switch (form_) {
    case Form::kEventually:
      if (!opened_) {
        fail(view, "its window never opened (the `after` condition never held; at " + seconds(t) +
                       ": " + after_->explain(view) + ")");
      } else {
        fail(view, "never true between " + seconds(*opened_) + " and " +
                       seconds(until_ ? std::min(*until_, t) : t) + "; at " + seconds(t) + ": " +
                       predicate_->explain(view));
      }
      break;
    case Form::kAlways:
    case Form::kNever:
      state_ = State::kPassed;
      break;
    case Form::kWithin:
      if (!after_) {
        fail(view, "not true by the end of the run at " + seconds(t) + " (deadline " +
                       seconds(from_ + deadline_) + "): " + predicate_->explain(view));
      } else {
        // A trigger too close to the end to be judged is not held against the run.
        state_ = State::kPassed;
      }
      break;
  }
}

}  // namespace susano::scenarios
