// The request/offered rules of `pasillo doctor` (qos_compat): each policy that keeps a
// writer and a reader apart is named, compatible pairs give none.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "components/cli/doctor/qos_compat.hpp"

namespace pasillo {
namespace doctor {
namespace {

EndpointRecord endpoint(bool writer) {
  EndpointRecord e;
  e.writer = writer;
  e.topic = "rt/x";
  e.type = "T";
  return e;
}

std::vector<std::string> policies(const EndpointRecord& w, const EndpointRecord& r) {
  std::vector<std::string> out;
  for (const QosMismatch& m : incompatible_policies(w, r)) out.push_back(m.policy);
  return out;
}

using Names = std::vector<std::string>;

TEST(DoctorQos, DefaultsMatch) {
  EXPECT_EQ(policies(endpoint(true), endpoint(false)), Names{});
}

TEST(DoctorQos, ReliableReaderOfBestEffortWriter) {
  EndpointRecord w = endpoint(true);
  EndpointRecord r = endpoint(false);
  r.qos.reliable = true;
  EXPECT_EQ(policies(w, r), Names{"reliability"});
  w.qos.reliable = true;
  r.qos.reliable = false;  // a best-effort reader of a reliable writer is fine
  EXPECT_EQ(policies(w, r), Names{});
}

TEST(DoctorQos, DurabilityOwnershipDeadlineLiveliness) {
  EndpointRecord w = endpoint(true);
  EndpointRecord r = endpoint(false);
  r.qos.durability = 1;  // transient local reader, volatile writer
  r.qos.exclusive = true;
  w.qos.deadline_s = 0.5;
  r.qos.deadline_s = 0.3;
  w.qos.lease_s = 2.0;
  r.qos.lease_s = 1.0;
  EXPECT_EQ(policies(w, r), (Names{"durability", "ownership", "deadline", "liveliness"}));
  w.qos.durability = 1;
  w.qos.exclusive = true;
  w.qos.deadline_s = 0.3;
  w.qos.lease_s = 1.0;
  EXPECT_EQ(policies(w, r), Names{});
}

TEST(DoctorQos, TypePartitionOrderRepresentation) {
  EndpointRecord w = endpoint(true);
  EndpointRecord r = endpoint(false);
  r.type = "U";
  w.qos.partitions = {"air"};
  r.qos.destination_order = 1;
  r.qos.representations = {2};
  EXPECT_EQ(policies(w, r),
            (Names{"type", "destination_order", "partition", "data_representation"}));
  r.type = "T";
  r.qos.partitions = {"a*"};  // a pattern on one side matches a name on the other
  w.qos.destination_order = 1;
  w.qos.representations = {2};
  EXPECT_EQ(policies(w, r), Names{});
}

}  // namespace
}  // namespace doctor
}  // namespace pasillo
