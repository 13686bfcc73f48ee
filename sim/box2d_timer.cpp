// Box2D 2.4 times every island and TOI solve for its profile (b2World::GetProfile) with
// gettimeofday, which Susano never reads: that profile cost 15-18% of a Division A match's CPU
// under perf. Debian's libbox2d exports b2Timer with default visibility and calls it through the
// PLT, so these definitions in the executable take the library's place (symbol interposition)
// without patching Box2D: the profile then reads zero. Physics does not depend on it.
#include <box2d/b2_timer.h>

b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}

void b2Timer::Reset() {}

float b2Timer::GetMilliseconds() const {
  return 0.0f;
}
