# Compile options for pasillo's own targets: strict warnings as errors, and
# the optional sanitizer build.

# Adds the project's warning set to TARGET (our code only, never generated or
# third-party code).
function(pasillo_target_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wconversion -Wshadow -Werror)
endfunction()

if(PASILLO_SANITIZE)
  # vptr checks need RTTI, which the core and the firmware app are built without.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(PASILLO_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # The fuzz tree (scripts/fuzz.sh): every library a fuzz target links is built with
  # libFuzzer's coverage instrumentation and the sanitizers, so its paths guide the
  # fuzzer and its bugs are caught; the targets add -fsanitize=fuzzer at link time.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr
                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
