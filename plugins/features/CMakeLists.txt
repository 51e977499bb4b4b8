find_package(OpenCV REQUIRED COMPONENTS core imgproc features2d)
file(GLOB_RECURSE features_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
homesight_add_plugin(features SOURCES ${features_sources} LIBS ${PCL_LIBRARIES} ${OpenCV_LIBS})
target_include_directories(homesight_features PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(homesight_features SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# SPRH relates its pairs in vectorised batches (common/surflet_pairs.h): square roots and
# divisions vectorise only without errno and trap semantics. Neither changes a value.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/sprh.cpp
                            PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
