# Instrumented builds (docs/reliability.md, "How it is checked"):
#  HOMESIGHT_SANITIZE  AddressSanitizer + UndefinedBehaviorSanitizer (CI: the whole test suite)
#  HOMESIGHT_TSAN      ThreadSanitizer (CI: the executor's threaded tests)
#  HOMESIGHT_FUZZ      libFuzzer targets in fuzz/ (clang only; ASan + UBSan + fuzzer coverage)
# At most one of them per build directory.
set(_homesight_instrumented 0)
foreach(opt HOMESIGHT_SANITIZE HOMESIGHT_TSAN HOMESIGHT_FUZZ)
  if(${opt})
    math(EXPR _homesight_instrumented "${_homesight_instrumented} + 1")
  endif()
endforeach()
if(_homesight_instrumented GREATER 1)
  message(FATAL_ERROR "HOMESIGHT_SANITIZE, HOMESIGHT_TSAN and HOMESIGHT_FUZZ are exclusive: use one build directory each")
endif()

# Eigen assumes malloc is unaligned under ASan (__SANITIZE_ADDRESS__) and frees with its own
# offset scheme, but the uninstrumented libpcl allocates Eigen-aligned clouds with plain malloc:
# freeing those here read before the block (heap-buffer-overflow). ASan's malloc is 16-byte
# aligned on x86-64, as glibc's is, so both sides use plain malloc/free.
set(_homesight_eigen_malloc EIGEN_MALLOC_ALREADY_ALIGNED=1)

if(HOMESIGHT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_definitions(${_homesight_eigen_malloc})
  add_link_options(-fsanitize=address,undefined)
endif()

if(HOMESIGHT_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

if(HOMESIGHT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HOMESIGHT_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
  # Everything gets coverage instrumentation and the sanitizers; only the fuzz executables link
  # libFuzzer's main (-fsanitize=fuzzer, see fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_compile_definitions(${_homesight_eigen_malloc})
  add_link_options(-fsanitize=address,undefined)
endif()

# GCC 12's libstdc++ <regex> trips -Wmaybe-uninitialized inside std::regex's own headers
# (regex_automaton.h, std_function.h) once the sanitizers change inlining. System-header noise,
# not our code: silenced for the framework files that use <regex>, in instrumented GCC builds only.
function(homesight_quiet_system_header_warnings)
  if((HOMESIGHT_SANITIZE OR HOMESIGHT_TSAN) AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND TARGET homesight_framework)
    set(dir ${CMAKE_SOURCE_DIR}/framework/src/config)
    set_source_files_properties(${dir}/loader.cpp ${dir}/validate.cpp ${dir}/yaml_tree.cpp
      TARGET_DIRECTORY homesight_framework PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
  endif()
endfunction()
