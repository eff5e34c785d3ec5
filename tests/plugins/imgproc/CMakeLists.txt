# The imgproc blocks, each checked against the same calls to plain OpenCV. The small functions
# the blocks are built on (ImgprocFunctions.cpp) are compiled in to be tested on their own.
inet_add_block_tests(inet_imgproc_tests
  SOURCES
    TestColor.cpp
    TestGeometry.cpp
    TestArithmetic.cpp
    TestFilter.cpp
    TestMorphology.cpp
    TestFunctions.cpp
    TestBadInput.cpp
    ${PROJECT_SOURCE_DIR}/plugins/imgproc/ImgprocFunctions.cpp
  LIBRARIES opencv_core)
target_include_directories(inet_imgproc_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/imgproc)
add_dependencies(inet_imgproc_tests inet_imgproc)
