# The one topic table (components/common/dds/topics.hpp): its QoS profiles exist in
# deploy/profiles/qos.xml and make real writers and readers, its types are the generated
# ones, and docs/COMPONENTS.md lists exactly its rows.
pasillo_add_test(test_topic_table
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_topic_table.cpp
  LIBS pasillo_testkit_dds)
