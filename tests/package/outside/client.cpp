// The installed DDS client: looks for servers on a domain where there are none and must say so in a sentence.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "eyeplant/remote/remote_client.hpp"
#include "eyeplant/wire/dds_config.hpp"

int main(int argc, char** argv) {
  eyeplant::client::RemoteOptions o;
  o.domain = argc > 1 ? static_cast<dds_domainid_t>(std::atoi(argv[1])) : 0;
  o.dds_config = eyeplant::wire::default_dds_config();
  o.discovery_timeout = std::chrono::milliseconds(500);
  try {
    eyeplant::client::RemoteClient c(o);
    c.wait_for_servers();
  } catch (const std::exception& e) {
    std::printf("no server, as expected: %s\n", e.what());
    return std::string(e.what()).find("within 0.5 s") == std::string::npos ? 1 : 0;
  }
  std::printf("found a server on an empty domain\n");
  return 1;
}
