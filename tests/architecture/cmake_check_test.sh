#!/usr/bin/env bash
# The CMake layering check must reject an upward edge: jetgroove_check_layering() on a toy
# project whose fdem links cfd fails with the layering message.
set -u
root="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/CMakeLists.txt" <<CM
cmake_minimum_required(VERSION 3.25)
project(layering_probe LANGUAGES CXX)
include("$root/cmake/JetgrooveLayering.cmake")
file(WRITE \${CMAKE_BINARY_DIR}/a.cpp "int f(){return 0;}")
add_library(common STATIC \${CMAKE_BINARY_DIR}/a.cpp)
add_library(cfd STATIC \${CMAKE_BINARY_DIR}/a.cpp)
add_library(fdem STATIC \${CMAKE_BINARY_DIR}/a.cpp)
target_link_libraries(fdem PRIVATE common cfd)
jetgroove_check_layering()
CM
out=$(cmake -S "$tmp" -B "$tmp/build" 2>&1)
if grep -q "target 'fdem' must not link 'cfd'" <<<"$out"; then
  echo "1 passed, 0 failed"
  exit 0
fi
echo "$out"
echo "0 passed, 1 failed"
exit 1
