# `pasillo launch`: the real process supervising real processes (order, readiness,
# prefixed output, restarts with back-off, required processes, shutdown, /dev/shm).
pasillo_add_test(test_launch SOURCES test_launch.cpp LIBS pasillo_testkit)
target_compile_definitions(test_launch PRIVATE PASILLO_CLI="$<TARGET_FILE:pasillo>")
add_dependencies(test_launch pasillo)
