# A consumer of the installed lvec through CMake (test/consumers/run.sh):
# find_package(lvec) and its targets lvec::f32, lvec::f64 (static) and
# lvec::f32_shared, lvec::f64_shared.
cmake_minimum_required(VERSION 3.13)
project(lvec_consumer C)
find_package(lvec 0.1 REQUIRED)
add_executable(consumer ../consumer.c)
target_link_libraries(consumer PRIVATE lvec::f32 lvec::f64)
set_target_properties(consumer PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_compile_options(consumer PRIVATE -Wall -Wextra -Werror)
if(TARGET lvec::f32_shared)
  add_executable(consumer_shared ../consumer.c)
  target_link_libraries(consumer_shared PRIVATE lvec::f32_shared lvec::f64_shared)
  set_target_properties(consumer_shared PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
endif()
get_target_property(_loc lvec::f32 IMPORTED_LOCATION)
message(STATUS "lvec::f32 is ${_loc}")
