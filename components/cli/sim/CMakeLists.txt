# `pasillo sim batch`: the simulator's batch evaluation, with the configuration
# loaders of components/common/config: no DDS.
add_library(pasillo_cli_sim STATIC sim_batch.cpp)
target_include_directories(pasillo_cli_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_cli_sim PUBLIC pasillo_sim pasillo_config
                                      PRIVATE nlohmann_json::nlohmann_json)
pasillo_target_warnings(pasillo_cli_sim)
pasillo_forbid_dependency(pasillo_cli_sim fastrtps fastcdr pasillo_idl pasillo_dds)
