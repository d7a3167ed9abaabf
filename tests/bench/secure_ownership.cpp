// secure_ownership: does a runtime change of a writer's ownership strength move
// the ownership of rt/yaw_cmd, on the loopback and on the secure profile?
// Printed, never asserted (docs/SECURITY.md, "Known limitation"): a reader with
// the gateway's identity and two writers (navigator strength 20,
// navigator_ground 10) writing every 50 ms; after 3 s either the weaker one is
// raised to 30 or the owner lowered to 5 with set_qos, as NavigatorNode does
// for `pasillo nav select --strength`; the owner is printed before and after.
// Fast DDS 2.9.1: both move the ownership on loopback, neither on secure.
//   secure_ownership [--security-dir DIR]  (default: material made by make_security.sh)
#include <stdlib.h>
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

#include "components/common/dds/node.hpp"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "tests/kit/child_process.hpp"

namespace {

using YawPubSub = pasillo::msg::YawCommandPubSubType;
using YawWriter = pasillo::dds::Writer<YawPubSub>;

void set_strength(YawWriter* writer, uint32_t strength) {
  eprosima::fastdds::dds::DataWriterQos qos;
  writer->get()->get_qos(qos);
  qos.ownership_strength().value = strength;
  writer->get()->set_qos(qos);
}

pasillo::dds::NodeOptions options(const std::string& profile, const std::string& identity,
                                  int domain) {
  pasillo::dds::NodeOptions o;
  o.name = "secure-ownership-" + identity;
  o.identity = identity;
  o.profile = profile;
  o.profiles_dir = std::string(PASILLO_SOURCE_DIR) + "/deploy/profiles";
  o.domain_id = domain;
  return o;
}

// One run: "raise" the weaker writer or "lower" the owner; prints the owners.
void run(const std::string& profile, const std::string& change) {
  const int domain = pasillo::kit::fresh_domain_id();
  std::mutex mutex;
  std::string owner;
  pasillo::dds::Node gateway(options(profile, "gateway", domain));
  gateway.make_reader<YawPubSub>(
      "rt/yaw_cmd", "yaw_cmd",
      [&](const pasillo::msg::YawCommand& c, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex);
        owner = c.source();
      });
  pasillo::dds::Node companion(options(profile, "navigator", domain));
  pasillo::dds::Node ground(options(profile, "navigator_ground", domain));
  YawWriter* a = companion.make_writer<YawPubSub>("rt/yaw_cmd", "yaw_cmd");
  set_strength(a, 20);
  YawWriter* b = ground.make_writer<YawPubSub>("rt/yaw_cmd", "yaw_cmd");
  set_strength(b, 10);
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    pasillo::msg::YawCommand c;
    for (uint32_t seq = 0; !stop; ++seq) {
      c.sequence_number(seq);
      c.source("navigator");
      a->write(c);
      c.source("navigator_ground");
      b->write(c);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  const auto owner_now = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return owner;
  };
  std::this_thread::sleep_for(std::chrono::seconds(3));
  const std::string before = owner_now();
  if (change == "raise") {
    set_strength(b, 30);
  } else {
    set_strength(a, 5);
  }
  std::this_thread::sleep_for(std::chrono::seconds(3));
  std::printf("%-8s %-44s owner before: %-22s after 3 s: %s\n", profile.c_str(),
              change == "raise" ? "navigator_ground raised 10 -> 30:"
                                : "navigator (the owner) lowered 20 -> 5:",
              before.c_str(), owner_now().c_str());
  std::fflush(stdout);
  stop = true;
  writer.join();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runtime ownership-strength changes of rt/yaw_cmd, loopback vs secure"};
  std::string security_dir;
  app.add_option("--security-dir", security_dir,
                 "material of make_security.sh (default: made now in a temporary folder)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  std::string made;
  if (security_dir.empty()) {
    char pattern[] = "/tmp/pasillo-secure-ownership-XXXXXX";
    if (::mkdtemp(pattern) == nullptr) {
      std::fprintf(stderr, "secure_ownership: cannot make a temporary folder\n");
      return 2;
    }
    made = pattern;
    security_dir = made + "/material";
    const std::string command = "'" + std::string(PASILLO_SOURCE_DIR) +
                                "/deploy/security/make_security.sh' '" + security_dir +
                                "' >/dev/null";
    if (std::system(command.c_str()) != 0) {
      std::fprintf(stderr, "secure_ownership: make_security.sh failed\n");
      return 2;
    }
  }
  ::setenv("PASILLO_SECURITY_DIR", security_dir.c_str(), 1);
  try {
    for (const char* profile : {"loopback", "secure"}) {
      run(profile, "raise");
      run(profile, "lower");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "secure_ownership: %s\n", e.what());
    return 2;
  }
  if (!made.empty()) (void)!std::system(("rm -rf '" + made + "'").c_str());
  return 0;
}
