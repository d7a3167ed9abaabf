# pasillo_mcap: the MCAP codec (records, zstd/lz4 chunk compression, writer,
# reader, and a pull cursor in log-time order on a thread of its own) written from the
# specification; no DDS (docs/RECORDING.md).
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PASILLO_ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(PASILLO_LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(Threads REQUIRED)
add_library(pasillo_mcap STATIC records.cpp compression.cpp source.cpp writer.cpp reader.cpp recover.cpp
                                log_time_cursor.cpp)
target_include_directories(pasillo_mcap PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_mcap PUBLIC Threads::Threads PRIVATE ZLIB::ZLIB PkgConfig::PASILLO_ZSTD PkgConfig::PASILLO_LZ4)
pasillo_target_warnings(pasillo_mcap)
pasillo_forbid_dependency(pasillo_mcap fastrtps fastcdr pasillo_idl pasillo_dds)
