// The robot loops' clock: CLOCK_MONOTONIC in ns, absolute sleeps, and a thread's timer slack set to 1 us (the
// default 50 us would make every period wake late by up to that much).
#pragma once

#include <cstdint>

namespace eyeplant {

std::int64_t mono_ns();
void sleep_until_mono_ns(std::int64_t t_ns);
void tighten_timer_slack();  // for the calling thread

}  // namespace eyeplant
