// Signing timestamps across gateway restarts: a small file holds a timestamp
// reserved ahead of everything signed (decimal, one line, mode 0600, written
// by rename). A restarted gateway resumes after it, so it never reuses a
// timestamp even after a crash or with its clock stepped back; the reservation
// is extended when less than half of it is left.
#ifndef PASILLO_GATEWAY_SIGNING_STATE_FILE_HPP
#define PASILLO_GATEWAY_SIGNING_STATE_FILE_HPP

#include <cstdint>
#include <string>

namespace pasillo {
namespace gateway {

/// Default reservation: 60 s of signing time [10 us].
constexpr uint64_t kSigningReserve = 6000000u;

class SigningStateFile {
 public:
  explicit SigningStateFile(std::string path, uint64_t reserve = kSigningReserve);

  /// Reads the file (absent: nothing reserved yet), reserves ahead of max(stored, clock)
  /// and writes it; *resume_after is the stored value (the signer continues after it).
  /// False with a one-line *error naming the file.
  bool open(uint64_t clock, uint64_t* resume_after, std::string* error);
  /// After signing up to `last_sent` [10 us]: extends the reservation when needed;
  /// false with *error when the file could not be written.
  bool keep(uint64_t last_sent, std::string* error);
  /// The timestamp reserved up to [10 us].
  uint64_t reserved() const { return reserved_; }
  const std::string& path() const { return path_; }

 private:
  bool store(uint64_t value, std::string* error);

  std::string path_;
  uint64_t reserve_;
  uint64_t reserved_ = 0;
};

}  // namespace gateway
}  // namespace pasillo

#endif  // PASILLO_GATEWAY_SIGNING_STATE_FILE_HPP
