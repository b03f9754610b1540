// One integration test's world: its own folder and cache, its own DDS domain over the loopback configuration,
// servers started as processes and clients as processes or in this process.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "eyeplant/remote/remote_client.hpp"
#include "process.hpp"

namespace eyeplant::test {

struct ServiceEnv {
  std::string dir;
  int domain;
  ServiceEnv(const std::string& name, int domain);
  std::vector<std::string> dds() const;
  // A server with the tests' surrogate (and no plan atlases unless `extra` names --atlas), waited for until it is
  // ready.
  std::unique_ptr<Process> server(const std::string& id, int workers = 2, std::vector<std::string> extra = {}) const;
  // Options of an in-process client in this test's domain.
  client::RemoteOptions remote() const;
  // `eyeplant ARGS...` in this test's domain.
  std::vector<std::string> client(std::vector<std::string> args) const;

 private:
  mutable int starts_ = 0;
};

// A goals file of n random goals within +-25 deg azimuth and +-20 deg elevation.
std::string goals_file(const std::string& dir, int n, unsigned seed);

}  // namespace eyeplant::test
