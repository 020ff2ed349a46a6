# Builds TARGET in BUILD_DIR and passes if the build fails with each of the
# regular expressions EXPECTED_1, EXPECTED_2, ... (as many as are given) in
# its output.
#   cmake -DBUILD_DIR=... -DTARGET=... -DEXPECTED_1=... [-DEXPECTED_2=...] -P expect_compile_error.cmake
if(NOT DEFINED EXPECTED_1)
  message(FATAL_ERROR "expect_compile_error.cmake: no EXPECTED_1 given")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target ${TARGET}
  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(result EQUAL 0)
  message(FATAL_ERROR "${TARGET} compiled: it must not")
endif()
set(i 1)
while(DEFINED EXPECTED_${i})
  if(NOT output MATCHES "${EXPECTED_${i}}")
    message(FATAL_ERROR "${TARGET} failed to compile without the message\n  ${EXPECTED_${i}}\nOutput:\n${output}")
  endif()
  math(EXPR i "${i} + 1")
endwhile()
message(STATUS "${TARGET} is refused with the expected messages")
