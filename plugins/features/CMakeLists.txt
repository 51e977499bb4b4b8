find_package(OpenCV REQUIRED COMPONENTS core imgproc features2d)
file(GLOB_RECURSE features_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
homesight_add_plugin(features SOURCES ${features_sources} LIBS ${PCL_LIBRARIES} ${OpenCV_LIBS})
target_include_directories(homesight_features PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(homesight_features SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# No feature reads errno or enables floating-point traps: square roots and divisions then
# vectorise (SPRH relates its pairs in batches, common/surflet_pairs.cpp). Neither flag changes
# a computed value.
target_compile_options(homesight_features PRIVATE -fno-math-errno -fno-trapping-math)
