// What the tests of the robot bridge share (test_robot.cpp, test_closed_loop.cpp): a process in a domain of its own
// on the loopback configuration, started until it says it is ready, and the emulated bridge.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "process.hpp"

namespace eyeplant::test {

// The options that put a process in `domain` on the loopback configuration.
std::vector<std::string> dds(int domain);
// argv with dds(domain), once its output says `ready` (a failed expectation if it exits first or never does).
std::unique_ptr<Process> start(std::vector<std::string> argv, int domain, const std::string& log,
                               const std::string& ready);
// The bridge's own program, `eyeplant-bridge` (`eyeplant bridge` is the same command line; the view, ROS 2 and
// benchmark tests run that one), with `extra` options, logging to dir/bridge.log, once it holds at the pretension.
std::unique_ptr<Process> start_bridge(const std::string& dir, int domain, const std::vector<std::string>& extra);

}  // namespace eyeplant::test
