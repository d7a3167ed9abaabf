// What `pasillo doctor` knows about a running system: the participants and
// endpoints discovery showed (with their announced identity and QoS), and the
// findings it draws from them (severity, kind, subject, message).
#ifndef PASILLO_COMPONENTS_CLI_DOCTOR_DOCTOR_MODEL_HPP
#define PASILLO_COMPONENTS_CLI_DOCTOR_DOCTOR_MODEL_HPP

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "components/common/dds/participant_identity.hpp"

namespace pasillo {
namespace doctor {

/// One discovered participant.
struct ParticipantRecord {
  std::string guid_prefix;            ///< GUID prefix, hex ("01.0f.ab...")
  std::string name;                   ///< participant name
  dds::ParticipantIdentity identity;  ///< what it announced (empty: not a pasillo participant)
  bool secure = false;                ///< announced a DDS Security identity token
  std::string certificate_subject;    ///< its certificate's subject (secure only)
  std::string state = "alive";        ///< alive | left | dropped (lease expired)
  bool only_in_clear = false;         ///< seen only by the plain listener of a secure doctor (never
                                      ///< authenticated by its secure participant)
  double first_seen_s = 0.0;          ///< [s] since the start of the listen window
  std::size_t writers = 0;            ///< writers seen
  std::size_t readers = 0;            ///< readers seen
};

/// The QoS of an endpoint that matching depends on (DDS request/offered rules).
struct EndpointQos {
  bool reliable = false;   ///< RELIABLE, else BEST_EFFORT
  int durability = 0;      ///< 0 volatile, 1 transient local, 2 transient, 3 persistent
  bool exclusive = false;  ///< EXCLUSIVE ownership, else SHARED
  int32_t strength = 0;    ///< ownership strength (writers)
  double deadline_s = std::numeric_limits<double>::infinity();  ///< [s] deadline period
  int liveliness = 0;  ///< 0 automatic, 1 manual by participant, 2 manual by topic
  double lease_s = std::numeric_limits<double>::infinity();  ///< [s] liveliness lease
  int destination_order = 0;            ///< 0 by reception, 1 by source timestamp
  std::vector<std::string> partitions;  ///< empty: the default partition
  std::vector<int> representations;     ///< data representation ids (empty: XCDR1)
};

/// One discovered writer or reader.
struct EndpointRecord {
  std::string guid;         ///< full GUID, text
  std::string participant;  ///< its participant's GUID prefix
  bool writer = false;      ///< writer, else reader
  std::string topic;        ///< DDS topic name
  std::string type;         ///< type name
  EndpointQos qos;          ///< matching-relevant QoS
  bool alive = true;        ///< false once removed
};

/// How bad a finding is; the exit status is the worst one (0 info, 1 warning, 2 error).
enum class Severity { kInfo = 0, kWarning = 1, kError = 2 };
/// "info", "warning", "error".
const char* severity_name(Severity severity);

/// One thing doctor found.
struct Finding {
  Severity severity = Severity::kInfo;  ///< how bad
  std::string kind;                     ///< stable identifier: qos_incompatible, no_readers, ...
  std::string subject;                  ///< what it is about: a topic, host, file, participant
  std::string message;                  ///< one line for the operator
};

/// Everything one doctor run saw and concluded.
struct Report {
  double duration_s = 0.0;                      ///< [s] listen time
  int domain_id = 0;                            ///< DDS domain
  std::string profile;                          ///< doctor's own participant profile
  std::vector<ParticipantRecord> participants;  ///< remote participants, by first sighting
  std::vector<EndpointRecord> endpoints;        ///< remote endpoints, by topic
  std::vector<Finding> findings;                ///< worst first
};

/// A participant for messages: "pasillo-laser (host lab1, pid 42)" or its GUID prefix.
std::string describe(const ParticipantRecord& participant);

}  // namespace doctor
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_DOCTOR_DOCTOR_MODEL_HPP
