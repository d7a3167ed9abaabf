# pasillo_eval: figures of merit over scans and navigator outputs (the free-command
# share), shared by `pasillo nav offline` and the benchmarks. Host-side, not flown.
add_library(pasillo_eval STATIC free_command.cpp)
add_library(pasillo::eval ALIAS pasillo_eval)
target_link_libraries(pasillo_eval PUBLIC pasillo::core)
set_target_properties(pasillo_eval PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS OFF)
target_compile_options(pasillo_eval PRIVATE -fno-exceptions -fno-rtti)
pasillo_target_warnings(pasillo_eval)
