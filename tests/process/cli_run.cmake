# Runs `dambreak run --preset martin-moyce` and checks the result JSON it writes.
execute_process(COMMAND ${DAMBREAK} run --preset martin-moyce --set time.end=0.1 --quiet --out cli_result.json
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "dambreak run failed with ${rc}")
endif()
file(READ cli_result.json result)
string(JSON status GET "${result}" status)
string(JSON rms GET "${result}" validation clock_fit rms_dZ)
string(JSON lost GET "${result}" stats particles_lost)
if(NOT status STREQUAL "completed" OR NOT lost EQUAL 0)
  message(FATAL_ERROR "unexpected result: status ${status}, lost ${lost}")
endif()
message(STATUS "martin-moyce to t = 0.1 s: rms dZ ${rms}")
