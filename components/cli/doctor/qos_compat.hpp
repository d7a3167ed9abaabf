// The DDS request/offered rules between one writer and one reader of a topic:
// which policies keep them from matching (reliability, durability, ownership,
// deadline, liveliness, destination order, partition, data representation,
// type name).
#ifndef PASILLO_COMPONENTS_CLI_DOCTOR_QOS_COMPAT_HPP
#define PASILLO_COMPONENTS_CLI_DOCTOR_QOS_COMPAT_HPP

#include <string>
#include <vector>

#include "components/cli/doctor/doctor_model.hpp"

namespace pasillo {
namespace doctor {

/// One policy that fails: its name ("reliability", ...) and why, both sides' values.
struct QosMismatch {
  std::string policy;  ///< reliability | durability | ownership | deadline | liveliness |
                       ///< destination_order | partition | data_representation | type
  std::string detail;  ///< "writer BEST_EFFORT, reader RELIABLE"
};

/// "VOLATILE", "TRANSIENT_LOCAL", "TRANSIENT", "PERSISTENT" ("?" for another kind).
const char* durability_name(int kind);
/// "AUTOMATIC", "MANUAL_BY_PARTICIPANT", "MANUAL_BY_TOPIC" ("?" for another kind).
const char* liveliness_name(int kind);

/// Every policy on which `writer` does not offer what `reader` requests (same topic).
std::vector<QosMismatch> incompatible_policies(const EndpointRecord& writer,
                                               const EndpointRecord& reader);

}  // namespace doctor
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_DOCTOR_QOS_COMPAT_HPP
