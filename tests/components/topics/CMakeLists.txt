# The one topic table (components/common/dds/topics.hpp): its QoS profiles exist in
# deploy/profiles/qos.xml and make real writers and readers, its types are the generated
# ones, and docs/COMPONENTS.md lists exactly its rows.
pasillo_add_test(test_topic_table
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_topic_table.cpp
  LIBS pasillo_testkit_dds)

# A recorded message back as the generated message (components/common/dds/recorded_message.hpp).
pasillo_add_test(test_recorded_message
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_recorded_message.cpp
  LIBS pasillo_recorded_message)
target_include_directories(test_recorded_message PRIVATE ${PROJECT_SOURCE_DIR})
