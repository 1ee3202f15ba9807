#pragma once
// A UdpServer configuration for tests: 127.0.0.1 only, every port chosen by the system (read
// them back with UdpServer::ports() after bind()), the given synch/auto mode and seed.
#include <cstdint>

#include "gliders/server/udp.h"

namespace gliders::server::testing {

inline UdpServerConfig loopback_server_config(bool synch_and_auto, std::uint64_t seed) {
  UdpServerConfig cfg;
  cfg.address = "127.0.0.1";
  ServerParams& sp = cfg.stadium.sp;
  sp.port = 0;
  sp.coach_port = 0;
  sp.olcoach_port = 0;
  sp.synch_mode = synch_and_auto;
  sp.auto_mode = synch_and_auto;
  cfg.stadium.seed = seed;
  return cfg;
}

}  // namespace gliders::server::testing
