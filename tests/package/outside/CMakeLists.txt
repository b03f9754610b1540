# A project outside eyeplant's tree that uses the installed package: find_package(eyeplant), eyeplant::core.
cmake_minimum_required(VERSION 3.25)
project(eyeplant_outside LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(eyeplant 0.3 REQUIRED)
add_executable(outside main.cpp)
target_link_libraries(outside PRIVATE eyeplant::core)
add_executable(outside_client client.cpp)
target_link_libraries(outside_client PRIVATE eyeplant::client)
