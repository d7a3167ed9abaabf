// RawCdrType: bytes in, bytes out (see raw_cdr_type.hpp).
#include "components/common/dds/raw_cdr_type.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>

namespace pasillo {
namespace dds {

namespace rtps = eprosima::fastrtps::rtps;

namespace {
// Initial payload size of the preallocated pools; samples of any size are taken
// (the recorder and player use a dynamic history memory policy).
constexpr uint32_t kTypicalSize = 16 * 1024;
constexpr std::size_t kEncapsulationSize = 4;
}  // namespace

RawCdrType::RawCdrType(const std::string& dds_type_name) {
  setName(dds_type_name.c_str());
  m_typeSize = kTypicalSize;
  m_isGetKeyDefined = false;
}

bool RawCdrType::serialize(void* data, rtps::SerializedPayload_t* payload) {
  const auto* sample = static_cast<const RawCdrSample*>(data);
  const std::size_t size = sample->bytes.size();
  if (size < kEncapsulationSize || size > payload->max_size) return false;
  std::memcpy(payload->data, sample->bytes.data(), size);
  payload->length = static_cast<uint32_t>(size);
  // Byte 1 of the encapsulation header: odd = little endian (CDR_LE, PL_CDR_LE, ...).
  payload->encapsulation = (sample->bytes[1] & 1) != 0 ? CDR_LE : CDR_BE;
  return true;
}

bool RawCdrType::deserialize(rtps::SerializedPayload_t* payload, void* data) {
  auto* sample = static_cast<RawCdrSample*>(data);
  sample->bytes.assign(payload->data, payload->data + payload->length);
  return payload->length >= kEncapsulationSize;
}

std::function<uint32_t()> RawCdrType::getSerializedSizeProvider(void* data) {
  const auto* sample = static_cast<const RawCdrSample*>(data);
  return [sample]() { return static_cast<uint32_t>(sample->bytes.size()); };
}

void* RawCdrType::createData() {
  return new RawCdrSample();
}

void RawCdrType::deleteData(void* data) {
  delete static_cast<RawCdrSample*>(data);
}

bool RawCdrType::getKey(void* /*data*/, rtps::InstanceHandle_t* /*handle*/, bool /*force_md5*/) {
  return false;
}

}  // namespace dds
}  // namespace pasillo
