# A plug-in written out of tree against the installed ImageNets package.
cmake_minimum_required(VERSION 3.25)
project(example_plugin LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(ImageNets 0.1 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core)
# Builds a Qt plug-in module that links LogicNet; example.json is its metadata.
inet_add_plugin(example SOURCES ExamplePlugin.cpp LIBRARIES ImageNets::Vision opencv_core)
