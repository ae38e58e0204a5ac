# A project of someone else's that flies an aeroform scene from its own code, against an installed
# aeroform: cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.20)
project(aeroform_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(aeroform 0.2 REQUIRED)
add_executable(fly fly.cc)
target_link_libraries(fly PRIVATE aeroform::engine)  # the front door alone
