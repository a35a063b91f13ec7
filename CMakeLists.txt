cmake_minimum_required(VERSION 3.18)
project(sinc VERSION 0.1.0 LANGUAGES CXX)

# Layout: native/src/<layer>/ (Eigen-only core, fast to compile, one library per folder),
# native/src/model (LibTorch model + training), native/tools/<tool>/ (one executable each), python/bindings
# (pybind11 module sinc._native), tests/native (one GoogleTest program per unit).
# Sources are globbed so adding a file never means editing this list.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SINC_BUILD_TESTS "Build GoogleTest programs" ON)
option(SINC_BUILD_PYTHON "Build the pybind11 extension" ON)
option(SINC_BUILD_TOOLS "Build native tools" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)
find_package(Torch REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# tinygltf: Debian 12 ships a shared library with a CMake config; where only the header is
# found, io_gltf.cpp compiles the implementation itself (no image decoding).
find_package(TinyGLTF CONFIG QUIET)
if(TARGET TinyGLTF::TinyGLTF)
  set(SINC_TINYGLTF TinyGLTF::TinyGLTF)
else()
  find_library(SINC_TINYGLTF_LIBRARY NAMES tinygltf)
  find_path(SINC_TINYGLTF_INCLUDE tiny_gltf.h REQUIRED)
  if(SINC_TINYGLTF_LIBRARY)
    set(SINC_TINYGLTF ${SINC_TINYGLTF_LIBRARY})
  else()
    set(SINC_TINYGLTF "")
    set(SINC_TINYGLTF_HEADER_ONLY ON)
  endif()
endif()

# --- core: one static library per folder of native/src, each linking only the layers below it,
# so a call against the layering fails to link (base < motion < analysis, text, render, retarget
# < io, compose < data < model). sinc_core is all of them (no LibTorch).
set(SINC_CORE_LAYERS base motion analysis text render retarget io compose data)
set(SINC_LAYER_DEPS_base "")
set(SINC_LAYER_DEPS_motion sinc_base)
set(SINC_LAYER_DEPS_analysis sinc_motion)
set(SINC_LAYER_DEPS_text sinc_motion)
set(SINC_LAYER_DEPS_render sinc_motion)
set(SINC_LAYER_DEPS_retarget sinc_motion)
set(SINC_LAYER_DEPS_io sinc_retarget ZLIB::ZLIB nlohmann_json::nlohmann_json ${SINC_TINYGLTF})
set(SINC_LAYER_DEPS_compose sinc_motion)
set(SINC_LAYER_DEPS_data sinc_io sinc_analysis sinc_text)
foreach(layer ${SINC_CORE_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/native/src/${layer}/*.cpp)
  add_library(sinc_${layer} STATIC ${layer_sources})
  target_include_directories(sinc_${layer} PUBLIC ${CMAKE_SOURCE_DIR}/native/include
                                           PRIVATE ${CMAKE_SOURCE_DIR}/native/src)
  target_link_libraries(sinc_${layer} PUBLIC Eigen3::Eigen Threads::Threads ${SINC_LAYER_DEPS_${layer}})
  target_compile_options(sinc_${layer} PRIVATE -Wall -Wextra)
endforeach()
target_compile_definitions(sinc_base PRIVATE SINC_DEFAULT_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")
if(SINC_TINYGLTF_HEADER_ONLY)
  target_compile_definitions(sinc_io PRIVATE SINC_TINYGLTF_HEADER_ONLY)
endif()
file(GLOB SINC_STRAY_SOURCES ${CMAKE_SOURCE_DIR}/native/src/*.cpp)
if(SINC_STRAY_SOURCES)
  message(FATAL_ERROR "native/src/*.cpp must live in a layer folder: ${SINC_STRAY_SOURCES}")
endif()
add_library(sinc_core INTERFACE)
foreach(layer ${SINC_CORE_LAYERS})
  target_link_libraries(sinc_core INTERFACE sinc_${layer})
endforeach()

# --- model: LibTorch VAE, training, generation ---
file(GLOB SINC_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/native/src/model/*.cpp)
if(SINC_MODEL_SOURCES)
  add_library(sinc_model STATIC ${SINC_MODEL_SOURCES})
  target_include_directories(sinc_model PUBLIC ${CMAKE_SOURCE_DIR}/native/include
                                        PRIVATE ${CMAKE_SOURCE_DIR}/native/src)
  # The prior's sampler calls BLAS's sgemm_ itself (prior_sampler.cpp): the same BLAS LibTorch
  # loads (libblas.so.3, OpenBLAS through Debian's alternatives); the runtime name serves where
  # no -dev link name is installed.
  find_library(SINC_BLAS_LIBRARY NAMES blas libblas.so.3 REQUIRED)
  target_link_libraries(sinc_model PUBLIC sinc_core ${TORCH_LIBRARIES} ${SINC_BLAS_LIBRARY})
  target_compile_options(sinc_model PRIVATE -Wall)
else()
  add_library(sinc_model INTERFACE)
  target_link_libraries(sinc_model INTERFACE sinc_core ${TORCH_LIBRARIES})
endif()

# Programs link only sinc_core unless a source includes a LibTorch-side header, so core
# tests and tools build without compiling or linking LibTorch.
function(sinc_link_for_sources target)
  set(needs_model OFF)
  foreach(src ${ARGN})
    file(READ ${src} text)
    if(text MATCHES "#include \"sinc/(model|generate|train|eval)[a-z_]*\\.h\"")
      set(needs_model ON)
    endif()
  endforeach()
  if(needs_model)
    target_link_libraries(${target} PRIVATE sinc_model)
  else()
    target_link_libraries(${target} PRIVATE sinc_core)
  endif()
endfunction()

# --- tools: native/tools/<name>/*.cpp -> sinc-<name> ---
if(SINC_BUILD_TOOLS)
  file(GLOB SINC_TOOL_DIRS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/native/tools/*)
  foreach(dir ${SINC_TOOL_DIRS})
    if(IS_DIRECTORY ${dir})
      get_filename_component(tool ${dir} NAME)
      file(GLOB tool_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
      if(tool_sources)
        add_executable(sinc-${tool} ${tool_sources})
        sinc_link_for_sources(sinc-${tool} ${tool_sources})
        if(EXISTS ${dir}/NEEDS_BENCHMARK)
          find_package(benchmark REQUIRED)
          target_link_libraries(sinc-${tool} PRIVATE benchmark::benchmark)
        endif()
      endif()
    endif()
  endforeach()
endif()

# --- tests: tests/native/test_<unit>.cpp -> one program each, labelled ---
if(SINC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB SINC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/native/test_*.cpp)
  foreach(src ${SINC_TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/native ${CMAKE_SOURCE_DIR}/native/src)
    sinc_link_for_sources(${name} ${src})
    target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
      SINC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      SINC_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data")
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(${name} PROPERTIES LABELS native ENVIRONMENT "SINC_DATA_CACHE=$ENV{SINC_DATA_CACHE}")
  endforeach()
endif()

# --- fuzz targets: native/fuzz/fuzz_<name>.cpp (issue "Free wording and hostile input") ---
# Always built: replay-<name>, the target over files without libFuzzer; tests/fuzz/<name>/ (the
# regression corpus: every finding, fixed) runs through it in `make test`. With SINC_FUZZ=ON
# (clang, the whole tree compiled with -fsanitize=address,undefined,fuzzer-no-link; see
# scripts/fuzz.sh): fuzz-<name>, the libFuzzer program.
option(SINC_FUZZ "build the libFuzzer targets (clang)" OFF)
file(GLOB SINC_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/native/fuzz/fuzz_*.cpp)
foreach(src ${SINC_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(REPLACE "fuzz_" "" target ${name})
  if(SINC_FUZZ)
    add_executable(fuzz-${target} ${src})
    target_link_options(fuzz-${target} PRIVATE -fsanitize=fuzzer)
    sinc_link_for_sources(fuzz-${target} ${src})
  else()
    add_executable(replay-${target} ${src} ${CMAKE_SOURCE_DIR}/native/fuzz/replay_main.cpp)
    sinc_link_for_sources(replay-${target} ${src})
    if(SINC_BUILD_TESTS AND EXISTS ${CMAKE_SOURCE_DIR}/tests/fuzz/${target})
      add_test(NAME fuzz_replay_${target} COMMAND replay-${target} ${CMAKE_SOURCE_DIR}/tests/fuzz/${target})
      set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS native)
    endif()
  endif()
endforeach()

# --- python extension sinc._native, placed in python/sinc for in-tree use ---
if(SINC_BUILD_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYTHON_EXECUTABLE ${Python3_EXECUTABLE})
  find_package(pybind11 CONFIG REQUIRED)
  file(GLOB SINC_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/bindings/*.cpp)
  if(SINC_BINDING_SOURCES)
    pybind11_add_module(_native ${SINC_BINDING_SOURCES})
    target_link_libraries(_native PRIVATE sinc_model)
    if(NOT SINC_PYTHON_OUTPUT_DIR)
      set(SINC_PYTHON_OUTPUT_DIR ${CMAKE_SOURCE_DIR}/python/sinc)
    endif()
    set_target_properties(_native PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SINC_PYTHON_OUTPUT_DIR})
  endif()
endif()
