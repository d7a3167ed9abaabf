# Parameters at run time (docs/PARAMS_LIVE.md): pasillo_params_text (values as text, the
# whole-set check of a set, YAML values written in place; no DDS) and pasillo_params (the
# ParamServer a component owns and the ParamClient of `pasillo param` and the viewer).
find_package(yaml-cpp REQUIRED)
add_library(pasillo_params_text STATIC param_text.cpp param_update.cpp yaml_values.cpp)
target_include_directories(pasillo_params_text PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_params_text PUBLIC pasillo::core yaml-cpp)
pasillo_target_warnings(pasillo_params_text)
pasillo_forbid_dependency(pasillo_params_text fastrtps fastcdr pasillo_idl pasillo_dds)

add_library(pasillo_params STATIC param_server.cpp param_client.cpp)
add_library(pasillo::params ALIAS pasillo_params)
target_link_libraries(pasillo_params PUBLIC pasillo_params_text pasillo::dds)
pasillo_target_warnings(pasillo_params)
