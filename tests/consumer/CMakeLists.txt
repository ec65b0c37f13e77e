# A project outside hypark that plans with its installed C++ package
# (README "From C++"; tests/package/install_test.sh builds and runs it).
cmake_minimum_required(VERSION 3.22)
project(hypark_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(hypark 0.1 REQUIRED)
add_executable(plan_example main.cpp)
target_link_libraries(plan_example PRIVATE hypark::planner)
