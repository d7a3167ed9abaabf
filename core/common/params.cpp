// Parameter tables: range checks, key paths, get/set and texts (see the header).
#include "core/common/params.hpp"

#include "core/common/math.hpp"

namespace pasillo {
namespace core {

namespace {

// Appends to a bounded, always terminated text.
struct Writer {
  char* out;
  size_t capacity;
  size_t n;

  Writer(char* o, size_t c) : out(o), capacity(c), n(0) {
    if (capacity > 0) out[0] = '\0';
  }
  void put(char c) {
    if (out == nullptr || capacity == 0) return;
    if (n + 1 < capacity) {
      out[n++] = c;
      out[n] = '\0';
    }
  }
  void text(const char* s) {
    for (; s != nullptr && *s != '\0'; ++s) put(*s);
  }
  void real(float v) {
    char buf[32];
    format_real(v, buf, sizeof buf);
    text(buf);
  }
  void integer(uint64_t v) {
    char buf[24];
    format_integer(v, false, buf, sizeof buf);
    text(buf);
  }
};

bool same_key(const char* key, const char* path, size_t n) {
  size_t i = 0;
  for (; i < n; ++i) {
    if (key[i] == '\0' || key[i] != path[i]) return false;
  }
  return key[i] == '\0';
}

uint64_t max_of_size(uint8_t size) {
  return size >= 8 ? ~0ull : ((1ull << (8u * size)) - 1ull);
}

uint64_t load_unsigned(const void* member, uint8_t size) {
  switch (size) {
    case 1: {
      uint8_t v;
      __builtin_memcpy(&v, member, 1);
      return v;
    }
    case 2: {
      uint16_t v;
      __builtin_memcpy(&v, member, 2);
      return v;
    }
    case 4: {
      uint32_t v;
      __builtin_memcpy(&v, member, 4);
      return v;
    }
    default: {
      uint64_t v;
      __builtin_memcpy(&v, member, 8);
      return v;
    }
  }
}

void store_unsigned(void* member, uint8_t size, uint64_t value) {
  switch (size) {
    case 1: {
      const uint8_t v = static_cast<uint8_t>(value);
      __builtin_memcpy(member, &v, 1);
      break;
    }
    case 2: {
      const uint16_t v = static_cast<uint16_t>(value);
      __builtin_memcpy(member, &v, 2);
      break;
    }
    case 4: {
      const uint32_t v = static_cast<uint32_t>(value);
      __builtin_memcpy(member, &v, 4);
      break;
    }
    default: __builtin_memcpy(member, &value, 8); break;
  }
}

// "in (0, 20]", ">= 0", "finite"; integers "in 1..10", ">= 1000".
void write_bounds(const ParamEntry& e, Writer* w, bool with_in) {
  const ParamRange& r = e.range;
  const bool lo = r.lo_kind != Bound::kNone;
  const bool hi = r.hi_kind != Bound::kNone;
  if (e.type == ParamType::kFloat || e.type == ParamType::kDouble) {
    if (lo && hi) {
      if (with_in) w->text("in ");
      w->put(r.lo_kind == Bound::kOpen ? '(' : '[');
      w->real(r.lo);
      w->text(", ");
      w->real(r.hi);
      w->put(r.hi_kind == Bound::kOpen ? ')' : ']');
    } else if (lo) {
      w->text(r.lo_kind == Bound::kOpen ? "> " : ">= ");
      w->real(r.lo);
    } else if (hi) {
      w->text(r.hi_kind == Bound::kOpen ? "< " : "<= ");
      w->real(r.hi);
    } else {
      w->text("finite");
    }
    return;
  }
  if (lo && hi) {
    if (with_in) w->text("in ");
    w->integer(r.ilo);
    w->text("..");
    w->integer(r.ihi);
  } else if (lo) {
    w->text(">= ");
    w->integer(r.ilo);
  } else if (hi) {
    w->text("<= ");
    w->integer(r.ihi);
  } else {
    w->text("0..");
    w->integer(max_of_size(e.size));
  }
}

void write_choices(const ParamEntry& e, Writer* w, const char* separator) {
  for (uint8_t i = 0; i < e.choice_count; ++i) {
    if (i > 0) w->text(separator);
    w->text(e.choices[i].name);
  }
}

bool float_in_range(const ParamRange& r, float v) {
  if (r.lo_kind == Bound::kClosed && !(v >= r.lo)) return false;
  if (r.lo_kind == Bound::kOpen && !(v > r.lo)) return false;
  if (r.hi_kind == Bound::kClosed && !(v <= r.hi)) return false;
  if (r.hi_kind == Bound::kOpen && !(v < r.hi)) return false;
  return true;
}

// A double against the float bounds, widened (never narrows the value).
bool double_in_range(const ParamRange& r, double v) {
  const double lo = static_cast<double>(r.lo);
  const double hi = static_cast<double>(r.hi);
  if (r.lo_kind == Bound::kClosed && !(v >= lo)) return false;
  if (r.lo_kind == Bound::kOpen && !(v > lo)) return false;
  if (r.hi_kind == Bound::kClosed && !(v <= hi)) return false;
  if (r.hi_kind == Bound::kOpen && !(v < hi)) return false;
  return true;
}

bool integer_in_range(const ParamRange& r, uint64_t v) {
  if (r.lo_kind != Bound::kNone && v < r.ilo) return false;
  if (r.hi_kind != Bound::kNone && v > r.ihi) return false;
  return true;
}

// Appends key (and a dot for groups) to path at n; the new length, or 0 when it does not fit.
size_t append_key(char* path, size_t n, const char* key, bool dot) {
  for (const char* k = key; *k != '\0'; ++k) {
    if (n + 2 >= kParamPathCapacity) return 0;
    path[n++] = *k;
  }
  if (dot && key[0] != '\0') path[n++] = '.';  // an included table adds no segment
  path[n] = '\0';
  return n;
}

// The entry named by seg[0..len) in table, its included tables searched too; its
// offset from the table's struct added to *at.
const ParamEntry* find_key(const ParamTable& table, const char* seg, size_t len, size_t* at) {
  for (size_t i = 0; i < table.count; ++i) {
    const ParamEntry& e = table.entries[i];
    if (e.type == ParamType::kGroup && e.key[0] == '\0') {
      size_t inner = 0;
      const ParamEntry* found = find_key(*e.group, seg, len, &inner);
      if (found != nullptr) {
        *at += e.offset + inner;
        return found;
      }
    } else if (same_key(e.key, seg, len)) {
      *at += e.offset;
      return &e;
    }
  }
  return nullptr;
}

// The lean pass: no texts, no paths (validate() runs on every scan in some kernels).
bool entry_in_range(const ParamEntry& e, const uint8_t* member) {
  const bool zero_off = (e.flags & kParamZeroOff) != 0;
  switch (e.type) {
    case ParamType::kFloat: {
      float v;
      __builtin_memcpy(&v, member, sizeof v);
      return is_finite(v) && ((zero_off && v == 0.0f) || float_in_range(e.range, v));
    }
    case ParamType::kDouble: {
      double v;
      __builtin_memcpy(&v, member, sizeof v);
      const bool finite = __builtin_isnan(v) == 0 && __builtin_isinf(v) == 0;
      return finite && ((zero_off && v == 0.0) || double_in_range(e.range, v));
    }
    case ParamType::kU8:
    case ParamType::kU16:
    case ParamType::kU32:
    case ParamType::kU64: {
      const uint64_t v = load_unsigned(member, e.size);
      return (zero_off && v == 0u) || integer_in_range(e.range, v);
    }
    case ParamType::kEnum: {
      const uint64_t v = load_unsigned(member, e.size);
      return v <= 0xFFFFFFFFull && param_choice_name(e, static_cast<uint32_t>(v)) != nullptr;
    }
    case ParamType::kBool:
    case ParamType::kText:
    case ParamType::kGroup: return true;
  }
  return true;
}

bool table_ok(const ParamTable& table, const uint8_t* base) {
  for (size_t i = 0; i < table.count; ++i) {
    const ParamEntry& e = table.entries[i];
    if (e.type == ParamType::kGroup) {
      if (!table_ok(*e.group, base + e.offset)) return false;
    } else if (!entry_in_range(e, base + e.offset)) {
      return false;
    }
  }
  return table.rules == nullptr || table.rules(base).is_ok();
}

bool check_table(const ParamTable& table, const uint8_t* base, char* path, size_t n,
                 ConfigCheck* out) {
  for (size_t i = 0; i < table.count; ++i) {
    const ParamEntry& e = table.entries[i];
    if (e.type == ParamType::kGroup) {
      const size_t m = append_key(path, n, e.key, true);
      if (!check_table(*e.group, base + e.offset, path, m == 0 ? n : m, out)) return false;
      path[n] = '\0';
      continue;
    }
    if (e.type == ParamType::kText) continue;
    // The reason goes straight into the result (no buffer per nesting level).
    if (!param_entry_ok(e, base + e.offset, out->reason, kConfigReasonCapacity)) {
      append_key(path, n, e.key, false);
      for (size_t k = 0; k < kConfigFieldCapacity; ++k) {
        out->field[k] = path[k];
        if (path[k] == '\0') break;
      }
      out->field[kConfigFieldCapacity - 1] = '\0';
      path[n] = '\0';
      return false;
    }
  }
  if (table.rules != nullptr) {
    ConfigCheck c = table.rules(base);
    if (!c.is_ok()) {
      *out = c.prefixed(path);
      return false;
    }
  }
  return true;
}

void visit_table(const ParamTable& table, size_t offset, char* path, size_t n, ParamVisitor visit,
                 void* context) {
  for (size_t i = 0; i < table.count; ++i) {
    const ParamEntry& e = table.entries[i];
    if (e.type == ParamType::kGroup) {
      const size_t m = append_key(path, n, e.key, true);
      visit_table(*e.group, offset + e.offset, path, m == 0 ? n : m, visit, context);
    } else {
      append_key(path, n, e.key, false);
      visit(path, e, offset + e.offset, context);
    }
    path[n] = '\0';
  }
}

}  // namespace

size_t format_integer(uint64_t value, bool hex, char* out, size_t capacity) {
  Writer w(out, capacity);
  char digits[24];
  size_t n = 0;
  const uint64_t base = hex ? 16u : 10u;
  do {
    const unsigned d = static_cast<unsigned>(value % base);
    digits[n++] = static_cast<char>(d < 10 ? '0' + d : 'A' + (d - 10));
    value /= base;
  } while (value != 0 && n < sizeof digits);
  if (hex) {
    w.text("0x");
    while (n < 16) digits[n++] = '0';
  }
  while (n > 0) w.put(digits[--n]);
  return w.n;
}

size_t format_real(float value, char* out, size_t capacity) {
  Writer w(out, capacity);
  if (is_nan(value)) {
    w.text("nan");
    return w.n;
  }
  if (value < 0.0f) {
    w.put('-');
    value = -value;
  }
  if (is_inf(value)) {
    w.text("inf");
    return w.n;
  }
  if (value == 0.0f) {
    w.put('0');
    return w.n;
  }
  // d in [1, 10) times 10^e, rounded to 6 significant digits.
  double d = value;
  int e = 0;
  while (d >= 10.0) {
    d /= 10.0;
    ++e;
  }
  while (d < 1.0) {
    d *= 10.0;
    --e;
  }
  uint32_t digits = static_cast<uint32_t>(d * 100000.0 + 0.5);
  if (digits >= 1000000u) {
    digits /= 10u;
    ++e;
  }
  char dig[6];
  for (int i = 5; i >= 0; --i) {
    dig[i] = static_cast<char>('0' + digits % 10u);
    digits /= 10u;
  }
  int count = 6;
  while (count > 1 && dig[count - 1] == '0') --count;
  if (e >= 0 && e < 10) {
    for (int i = 0; i <= e; ++i) w.put(i < count ? dig[i] : '0');
    if (count > e + 1) {
      w.put('.');
      for (int i = e + 1; i < count; ++i) w.put(dig[i]);
    }
  } else if (e < 0 && e >= -6) {
    w.text("0.");
    for (int i = -1; i > e; --i) w.put('0');
    for (int i = 0; i < count; ++i) w.put(dig[i]);
  } else {
    w.put(dig[0]);
    if (count > 1) {
      w.put('.');
      for (int i = 1; i < count; ++i) w.put(dig[i]);
    }
    w.put('e');
    w.put(e < 0 ? '-' : '+');
    w.integer(static_cast<uint64_t>(e < 0 ? -e : e));
  }
  return w.n;
}

const char* param_type_name(ParamType type) {
  switch (type) {
    case ParamType::kFloat: return "float";
    case ParamType::kDouble: return "double";
    case ParamType::kBool: return "bool";
    case ParamType::kU8: return "uint8";
    case ParamType::kU16: return "uint16";
    case ParamType::kU32: return "uint32";
    case ParamType::kU64: return "uint64";
    case ParamType::kEnum: return "enum";
    case ParamType::kText: return "text";
    case ParamType::kGroup: return "group";
  }
  return "unknown";
}

const char* param_choice_name(const ParamEntry& entry, uint32_t value) {
  for (uint8_t i = 0; i < entry.choice_count; ++i) {
    if (entry.choices[i].value == value) return entry.choices[i].name;
  }
  return nullptr;
}

bool param_entry_ok(const ParamEntry& e, const void* member, char* reason, size_t capacity) {
  Writer w(reason, capacity);
  if (entry_in_range(e, static_cast<const uint8_t*>(member))) return true;
  if (e.type == ParamType::kEnum) {
    w.text("must be one of ");
    write_choices(e, &w, ", ");
    return false;
  }
  w.text("must be ");
  if ((e.flags & kParamZeroOff) != 0) w.text("0 or ");
  write_bounds(e, &w, true);
  if (e.unit[0] != '\0') {
    w.put(' ');
    w.text(e.unit);
  }
  return false;
}

ConfigCheck params_check(const ParamTable& table, const void* object, const char* prefix) {
  if (table_ok(table, static_cast<const uint8_t*>(object))) return ConfigCheck::ok();
  char path[kParamPathCapacity];
  const size_t n = append_key(path, 0, prefix == nullptr ? "" : prefix, false);
  ConfigCheck out = ConfigCheck::ok();
  check_table(table, static_cast<const uint8_t*>(object), path, n, &out);
  return out;
}

const ParamEntry* param_find(const ParamTable& table, const char* path, size_t* offset) {
  if (path == nullptr) return nullptr;
  const ParamTable* t = &table;
  size_t at = 0;
  const char* seg = path;
  while (true) {
    size_t len = 0;
    while (seg[len] != '\0' && seg[len] != '.') ++len;
    const bool last = seg[len] == '\0';
    const ParamEntry* found = find_key(*t, seg, len, &at);
    if (found == nullptr) return nullptr;
    if (found->type == ParamType::kGroup) {
      if (last) return nullptr;
      t = found->group;
      seg += len + 1;
      continue;
    }
    if (!last) return nullptr;
    if (offset != nullptr) *offset = at;
    return found;
  }
}

void param_load(const ParamEntry& e, const void* member, ParamValue* out) {
  out->real = 0.0f;
  out->integer = 0u;
  switch (e.type) {
    case ParamType::kFloat: {
      float f;
      __builtin_memcpy(&f, member, sizeof f);
      out->real = static_cast<double>(f);
      break;
    }
    case ParamType::kDouble: __builtin_memcpy(&out->real, member, sizeof(double)); break;
    case ParamType::kBool: {
      bool b;
      __builtin_memcpy(&b, member, sizeof(bool));
      out->integer = b ? 1u : 0u;
      break;
    }
    case ParamType::kU8:
    case ParamType::kU16:
    case ParamType::kU32:
    case ParamType::kU64:
    case ParamType::kEnum: out->integer = load_unsigned(member, e.size); break;
    case ParamType::kText:
    case ParamType::kGroup: break;
  }
}

Status param_get(const ParamTable& table, const void* object, const char* path, ParamValue* out) {
  size_t offset = 0;
  const ParamEntry* e = param_find(table, path, &offset);
  if (e == nullptr || e->type == ParamType::kText || out == nullptr) {
    return Status::kInvalidArgument;
  }
  param_load(*e, static_cast<const uint8_t*>(object) + offset, out);
  return Status::kOk;
}

Status param_store(const ParamTable& table, void* object, const char* path, ParamValue value) {
  size_t offset = 0;
  const ParamEntry* e = param_find(table, path, &offset);
  if (e == nullptr || e->type == ParamType::kText) return Status::kInvalidArgument;
  uint8_t* member = static_cast<uint8_t*>(object) + offset;
  if (e->type == ParamType::kFloat) {
    const float f = static_cast<float>(value.real);
    __builtin_memcpy(member, &f, sizeof f);
    return Status::kOk;
  }
  if (e->type == ParamType::kDouble) {
    __builtin_memcpy(member, &value.real, sizeof(double));
    return Status::kOk;
  }
  if (e->type == ParamType::kBool) {
    if (value.integer > 1u) return Status::kInvalidArgument;
    const bool b = value.integer == 1u;
    __builtin_memcpy(member, &b, sizeof(bool));
    return Status::kOk;
  }
  if (value.integer > max_of_size(e->size)) return Status::kInvalidArgument;
  store_unsigned(member, e->size, value.integer);
  return Status::kOk;
}

void params_visit(const ParamTable& table, ParamVisitor visit, void* context) {
  char path[kParamPathCapacity];
  path[0] = '\0';
  visit_table(table, 0, path, 0, visit, context);
}

size_t param_format_value(const ParamEntry& e, const ParamValue& v, char* out, size_t capacity) {
  Writer w(out, capacity);
  switch (e.type) {
    case ParamType::kFloat:
    case ParamType::kDouble: w.real(static_cast<float>(v.real)); break;
    case ParamType::kBool: w.text(v.integer != 0u ? "true" : "false"); break;
    case ParamType::kEnum: {
      const char* name = v.integer <= 0xFFFFFFFFull
                             ? param_choice_name(e, static_cast<uint32_t>(v.integer))
                             : nullptr;
      if (name != nullptr) {
        w.text(name);
      } else {
        w.integer(v.integer);
      }
      break;
    }
    case ParamType::kU8:
    case ParamType::kU16:
    case ParamType::kU32:
    case ParamType::kU64: {
      char buf[24];
      format_integer(v.integer, (e.flags & kParamHex) != 0, buf, sizeof buf);
      w.text(buf);
      break;
    }
    case ParamType::kText:
    case ParamType::kGroup: break;
  }
  return w.n;
}

size_t param_format_range(const ParamEntry& e, char* out, size_t capacity) {
  Writer w(out, capacity);
  switch (e.type) {
    case ParamType::kBool: w.text("true | false"); break;
    case ParamType::kEnum: write_choices(e, &w, " | "); break;
    case ParamType::kText: w.text("text"); break;
    case ParamType::kGroup: break;
    case ParamType::kFloat:
    case ParamType::kDouble:
    case ParamType::kU8:
    case ParamType::kU16:
    case ParamType::kU32:
    case ParamType::kU64:
      if ((e.flags & kParamZeroOff) != 0) w.text("0 or ");
      write_bounds(e, &w, false);
      break;
  }
  return w.n;
}

}  // namespace core
}  // namespace pasillo
