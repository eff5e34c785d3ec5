# A robot application that runs an ImageNets net with no GUI, built against the installed package.
cmake_minimum_required(VERSION 3.25)
project(robot_app LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(ImageNets 0.1 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
add_executable(robot-app main.cpp)
target_link_libraries(robot-app PRIVATE ImageNets::LogicNet ImageNets::Vision ImageNets::Remote opencv_imgcodecs)
