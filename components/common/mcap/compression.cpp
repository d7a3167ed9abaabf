// zstd and lz4-frame compression of chunk records.
#include "components/common/mcap/compression.hpp"

#include <lz4frame.h>
#include <zstd.h>

namespace pasillo {
namespace mcap {
namespace {

bool lz4_compress(const uint8_t* data, std::size_t size, Bytes& out, std::string& error) {
  LZ4F_preferences_t prefs{};
  prefs.frameInfo.contentSize = size;
  out.resize(LZ4F_compressFrameBound(size, &prefs));
  const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), data, size, &prefs);
  if (LZ4F_isError(n)) {
    error = std::string("lz4 compression failed: ") + LZ4F_getErrorName(n);
    return false;
  }
  out.resize(n);
  return true;
}

bool lz4_decompress(const uint8_t* data, std::size_t size, Bytes& out, std::string& error) {
  LZ4F_dctx* ctx = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) {
    error = "lz4: no decompression context";
    return false;
  }
  std::size_t in_pos = 0;
  std::size_t out_pos = 0;
  std::size_t hint = 1;
  while (hint != 0) {
    std::size_t in_n = size - in_pos;
    std::size_t out_n = out.size() - out_pos;
    hint = LZ4F_decompress(ctx, out.data() + out_pos, &out_n, data + in_pos, &in_n, nullptr);
    if (LZ4F_isError(hint)) {
      error = std::string("lz4 frame: ") + LZ4F_getErrorName(hint);
      break;
    }
    in_pos += in_n;
    out_pos += out_n;
    if (hint != 0 && in_n == 0 && out_n == 0) {
      error = in_pos == size ? "lz4 frame: ends early" : "lz4 frame: more data than announced";
      break;
    }
  }
  LZ4F_freeDecompressionContext(ctx);
  if (hint != 0) return false;
  if (out_pos != out.size() || in_pos != size) {
    error = "lz4 frame: size differs from the chunk's uncompressed size";
    return false;
  }
  return true;
}

}  // namespace

const char* compression_name(Compression compression) {
  switch (compression) {
    case Compression::kZstd: return "zstd";
    case Compression::kLz4: return "lz4";
    case Compression::kNone: break;
  }
  return "";
}

bool parse_compression(const std::string& name, Compression& compression) {
  if (name == "none" || name.empty()) {
    compression = Compression::kNone;
  } else if (name == "zstd") {
    compression = Compression::kZstd;
  } else if (name == "lz4") {
    compression = Compression::kLz4;
  } else {
    return false;
  }
  return true;
}

namespace {

// A zstd compression context, freed with its thread.
struct ZstdContext {
  ZSTD_CCtx* ctx = ZSTD_createCCtx();
  ZstdContext() = default;
  ZstdContext(const ZstdContext&) = delete;
  ZstdContext& operator=(const ZstdContext&) = delete;
  ~ZstdContext() { ZSTD_freeCCtx(ctx); }
};

}  // namespace

bool compress(Compression compression, const uint8_t* data, std::size_t size, Bytes& out,
              std::string& error) {
  switch (compression) {
    case Compression::kNone: out.assign(data, data + size); return true;
    case Compression::kLz4: return lz4_compress(data, size, out, error);
    case Compression::kZstd: {
      // One context per thread, reused: its tables are allocated once, so a recorder's heap
      // does not step each time a chunk is larger than before (ZSTD_compress made a context
      // per call, sized by the input). The output is the same bytes.
      static thread_local ZstdContext zstd;
      out.resize(ZSTD_compressBound(size));
      const std::size_t n = zstd.ctx != nullptr
                                ? ZSTD_compressCCtx(zstd.ctx, out.data(), out.size(), data, size, 1)
                                : ZSTD_compress(out.data(), out.size(), data, size, 1);
      if (ZSTD_isError(n)) {
        error = std::string("zstd compression failed: ") + ZSTD_getErrorName(n);
        return false;
      }
      out.resize(n);
      return true;
    }
  }
  error = "unknown compression";
  return false;
}

bool decompress(const std::string& name, const uint8_t* data, std::size_t size,
                std::size_t uncompressed_size, Bytes& out, std::string& error) {
  out.assign(uncompressed_size, 0);
  if (name.empty()) {
    if (size != uncompressed_size) {
      error = "uncompressed chunk: records size differs from its uncompressed size";
      return false;
    }
    if (size > 0) out.assign(data, data + size);
    return true;
  }
  if (name == "lz4") return lz4_decompress(data, size, out, error);
  if (name == "zstd") {
    const std::size_t n = ZSTD_decompress(out.data(), out.size(), data, size);
    if (ZSTD_isError(n)) {
      error = std::string("zstd: ") + ZSTD_getErrorName(n);
      return false;
    }
    if (n != uncompressed_size) {
      error = "zstd: size differs from the chunk's uncompressed size";
      return false;
    }
    return true;
  }
  error = "unsupported compression \"" + name + "\"";
  return false;
}

}  // namespace mcap
}  // namespace pasillo
