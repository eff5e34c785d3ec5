# The analysis blocks, each checked against the same calls to plain OpenCV (bgsegm, saliency,
# img_hash), their refusals of bad input, and the demo net nets/moving-people.inet (which needs
# the io and capture plug-ins' blocks).
inet_add_block_tests(inet_analysis_tests
  SOURCES TestAnalysis.cpp
  LIBRARIES opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio opencv_objdetect opencv_bgsegm
            opencv_saliency opencv_img_hash)
add_dependencies(inet_analysis_tests inet_analysis inet_io inet_capture)
