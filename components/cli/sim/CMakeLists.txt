# `pasillo sim batch`: the simulator's batch evaluation. The configuration loaders it
# reads deploy/config with are still in pasillo_dds (components/common/dds/config.*).
add_library(pasillo_cli_sim STATIC sim_batch.cpp)
target_include_directories(pasillo_cli_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_cli_sim PUBLIC pasillo_sim pasillo::dds
                                      PRIVATE nlohmann_json::nlohmann_json)
pasillo_target_warnings(pasillo_cli_sim)
