// Parameter descriptions (PX4's parameter definitions as the model): ONE table
// per configuration struct naming each member's key, type, unit, range and a
// one-line doc; nested structs are group entries pointing to their own table
// (NdConfig is described once, reused in NavigatorConfig and FirmwareConfig).
// Defaults stay the structs' member initialisers: listings read them from a
// default-constructed struct. From a table: the range check every validate()
// is built on (plus the table's few hand-written cross-field rules), get/set by
// key path ("nd.margin_m"; set is validate-then-commit, never half-applied),
// iteration, and the texts of ranges and values (freestanding, no stdio).
#ifndef PASILLO_CORE_COMMON_PARAMS_HPP
#define PASILLO_CORE_COMMON_PARAMS_HPP

#include <stddef.h>
#include <stdint.h>

#include "core/common/status.hpp"

namespace pasillo {
namespace core {

/// Storage type of a parameter.
enum class ParamType : uint8_t {
  kFloat = 0,  ///< float
  kDouble,     ///< double (host configs: the simulator's, the viewer's; bounds are float)
  kBool,       ///< bool
  kU8,         ///< uint8_t
  kU16,        ///< uint16_t
  kU32,        ///< uint32_t
  kU64,        ///< uint64_t
  kEnum,       ///< an enum (or an integer restricted to named values), `size` bytes
  kText,       ///< text handled by the host's loader (no storage in the struct)
  kGroup,      ///< a nested table (key "": its entries are this section's, see param_include)
};

/// How a range bound compares.
enum class Bound : uint8_t {
  kNone = 0,  ///< unbounded on this side
  kClosed,    ///< the bound itself is allowed
  kOpen,      ///< the bound itself is not allowed
};

/// Entry flags.
constexpr uint8_t kParamHex = 1u;      ///< listed in hexadecimal (addresses)
constexpr uint8_t kParamZeroOff = 2u;  ///< 0 is allowed outside the range ("0 = off")

/// Range of a number: floats (and doubles, compared against the widened bounds) use
/// lo/hi, integers ilo/ihi.
struct ParamRange {
  Bound lo_kind;  ///< lower bound kind
  Bound hi_kind;  ///< upper bound kind
  float lo;       ///< lower bound (kFloat)
  float hi;       ///< upper bound (kFloat)
  uint32_t ilo;   ///< lower bound (integers)
  uint32_t ihi;   ///< upper bound (integers)
};

/// [lo, hi] for a float.
constexpr ParamRange closed(float lo, float hi) {
  return ParamRange{Bound::kClosed, Bound::kClosed, lo, hi, 0u, 0u};
}
/// (lo, hi] for a float.
constexpr ParamRange open_closed(float lo, float hi) {
  return ParamRange{Bound::kOpen, Bound::kClosed, lo, hi, 0u, 0u};
}
/// Any finite float.
constexpr ParamRange finite() {
  return ParamRange{Bound::kNone, Bound::kNone, 0.0f, 0.0f, 0u, 0u};
}
/// lo..hi for an integer.
constexpr ParamRange counts(uint32_t lo, uint32_t hi) {
  return ParamRange{Bound::kClosed, Bound::kClosed, 0.0f, 0.0f, lo, hi};
}
/// No range (bool, enum, text, group, full-width integers).
constexpr ParamRange unranged() {
  return ParamRange{Bound::kNone, Bound::kNone, 0.0f, 0.0f, 0u, 0u};
}

/// One named value of an enum entry.
struct ParamChoice {
  const char* name;  ///< text in files and listings
  uint32_t value;    ///< stored value
};

struct ParamTable;

/// One parameter (or group) of a table.
struct ParamEntry {
  const char* key;             ///< key in its section (the member's name)
  ParamType type;              ///< storage type
  uint8_t size;                ///< bytes of the member
  uint8_t flags;               ///< kParamHex, kParamZeroOff
  size_t offset;               ///< offsetof the member in the table's struct [bytes]
  const char* unit;            ///< "m", "rad/s", ... ("" when none)
  ParamRange range;            ///< allowed values of numbers
  const ParamChoice* choices;  ///< kEnum: the named values
  uint8_t choice_count;        ///< kEnum: entries of choices
  const ParamTable* group;     ///< kGroup: the nested table
  const char* special;         ///< special values, e.g. "0 = off" ("" when none)
  const char* doc;             ///< one-line description
};

/// The description of one configuration struct.
struct ParamTable {
  const char* name;           ///< the struct's name ("NdConfig")
  const ParamEntry* entries;  ///< its entries, in file order
  size_t count;               ///< entries
  /// Cross-field rules written by hand (key paths relative to this table); may be null.
  ConfigCheck (*rules)(const void* object);
};

/// Member slot of an entry: key = member name, storage type and size from the member.
struct ParamSlot {
  const char* key;  ///< the member's name
  ParamType type;   ///< from the member's type
  uint8_t size;     ///< sizeof the member [bytes]
  size_t offset;    ///< offsetof the member [bytes]
};

/// Storage type of a member type (enums: kEnum; unsupported types do not compile).
template <class T, bool IsEnum = __is_enum(T)>
struct ParamTypeOf {
  static constexpr ParamType value = ParamType::kEnum;
};
template <>
struct ParamTypeOf<float, false> {
  static constexpr ParamType value = ParamType::kFloat;
};
template <>
struct ParamTypeOf<double, false> {
  static constexpr ParamType value = ParamType::kDouble;
};
template <>
struct ParamTypeOf<bool, false> {
  static constexpr ParamType value = ParamType::kBool;
};
template <>
struct ParamTypeOf<uint8_t, false> {
  static constexpr ParamType value = ParamType::kU8;
};
template <>
struct ParamTypeOf<uint16_t, false> {
  static constexpr ParamType value = ParamType::kU16;
};
template <>
struct ParamTypeOf<uint32_t, false> {
  static constexpr ParamType value = ParamType::kU32;
};
template <>
struct ParamTypeOf<uint64_t, false> {
  static constexpr ParamType value = ParamType::kU64;
};

/// The slot of a member of type T at offset, named key.
template <class T>
constexpr ParamSlot make_param_slot(const char* key, size_t offset) {
  return ParamSlot{key, ParamTypeOf<T>::value, static_cast<uint8_t>(sizeof(T)), offset};
}
/// The slot of Struct::member (key = the member's name).
#define PASILLO_PARAM_SLOT(Struct, member) \
  ::pasillo::core::make_param_slot<decltype(Struct::member)>(#member, offsetof(Struct, member))

/// A number or bool entry.
constexpr ParamEntry param(ParamSlot s, const char* unit, ParamRange range, const char* doc,
                           const char* special = "", uint8_t flags = 0u) {
  return ParamEntry{s.key, s.type,  s.size, flags,   s.offset, unit,
                    range, nullptr, 0u,     nullptr, special,  doc};
}
/// An enum entry (also an integer restricted to named values) [-].
template <size_t N>
constexpr ParamEntry param_enum(ParamSlot s, const ParamChoice (&choices)[N], const char* unit,
                                const char* doc) {
  return ParamEntry{s.key,   ParamType::kEnum,        s.size,  0u, s.offset, unit, unranged(),
                    choices, static_cast<uint8_t>(N), nullptr, "", doc};
}
/// A nested table at offset (offsetof the member; 0 for a file section over a flat struct).
constexpr ParamEntry param_group(const char* key, size_t offset, const ParamTable& table,
                                 const char* doc) {
  return ParamEntry{key,        ParamType::kGroup, 0u, 0u,     offset, "",
                    unranged(), nullptr,           0u, &table, "",     doc};
}
/// A nested table whose entries are this section's own keys (no key of its own): one
/// description shared by two sections, e.g. both ends' `signing:` (offsetof the member).
constexpr ParamEntry param_include(size_t offset, const ParamTable& table, const char* doc) {
  return param_group("", offset, table, doc);
}
/// A text key the host's loader reads itself (a file path, a frame id): no storage here.
constexpr ParamEntry param_text(const char* key, const char* doc, const char* special = "") {
  return ParamEntry{key,        ParamType::kText, 0u, 0u,      0u,      "",
                    unranged(), nullptr,          0u, nullptr, special, doc};
}

/// A value read or written by key path: real for kFloat and kDouble, integer for the
/// others (bool 0/1, an enum's stored value).
struct ParamValue {
  double real;       ///< kFloat and kDouble value
  uint64_t integer;  ///< bool, integer and enum value
};

/// Longest key path [chars] (with the terminator).
constexpr size_t kParamPathCapacity = kConfigFieldCapacity;

/// Range check of a struct against its table (groups recursively, then each
/// table's rules); the failing field is named by its full key path after
/// prefix ("nd." when an NdConfig checks itself as part of a navigator).
ConfigCheck params_check(const ParamTable& table, const void* object, const char* prefix = "");
/// Check of one entry's member at `member` (its address): "" when fine, else the
/// reason ("must be in (0, 20] m") in reason [chars].
bool param_entry_ok(const ParamEntry& entry, const void* member, char* reason, size_t capacity);

/// The leaf entry at key path ("nd.margin_m"); its offset from the struct's start
/// in *offset (may be null). Null when no such entry (or the path names a group).
const ParamEntry* param_find(const ParamTable& table, const char* path, size_t* offset);
/// Reads the member of entry at member into *out.
void param_load(const ParamEntry& entry, const void* member, ParamValue* out);
/// Value by key path; kInvalidArgument for an unknown path or a kText entry.
Status param_get(const ParamTable& table, const void* object, const char* path, ParamValue* out);
/// Writes value into the member at key path WITHOUT any check (set() below checks):
/// kInvalidArgument for an unknown path, a text entry or a value that does not fit
/// the storage.
Status param_store(const ParamTable& table, void* object, const char* path, ParamValue value);

/// Sets one value by key path, validate-then-commit: a copy is changed and checked
/// against the whole table (rules included); *object changes only when it passes.
template <class T>
ConfigCheck param_set(const ParamTable& table, T* object, const char* path, ParamValue value) {
  T copy = *object;
  if (param_store(table, &copy, path, value) != Status::kOk) {
    return ConfigCheck::fail(path, "unknown key or a value that does not fit it");
  }
  ConfigCheck check = params_check(table, &copy);
  if (check.is_ok()) *object = copy;
  return check;
}

/// Called for every leaf entry: its full key path, the entry, its offset from the
/// struct's start [bytes] and the caller's context.
typedef void (*ParamVisitor)(const char* path, const ParamEntry& entry, size_t offset,
                             void* context);
/// Visits every leaf (non-group) entry in table order, depth first.
void params_visit(const ParamTable& table, ParamVisitor visit, void* context);

/// Name of a choice value, null when the value is not one of the entry's choices.
const char* param_choice_name(const ParamEntry& entry, uint32_t value);
/// Stable lower-case type name: "float", "bool", "uint8", ..., "enum", "text", "group".
const char* param_type_name(ParamType type);
/// Text of a float (up to 6 significant digits, shortest form) into out; its length.
size_t format_real(float value, char* out, size_t capacity);
/// Text of an unsigned integer (hex with 0x when hex) into out; its length.
size_t format_integer(uint64_t value, bool hex, char* out, size_t capacity);
/// Text of a value as files write it (choice name, true/false, number) into out; its length.
size_t param_format_value(const ParamEntry& entry, const ParamValue& value, char* out,
                          size_t capacity);
/// Text of the allowed values ("(0, 20]", "0..64", "0 or [1200, 999999]",
/// "axis | potential | nd", "true | false") into out; its length.
size_t param_format_range(const ParamEntry& entry, char* out, size_t capacity);

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_COMMON_PARAMS_HPP
