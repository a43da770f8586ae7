# verify: the Promela model and SPIN (docs/verification.md). The tests need
# spin and cc and skip (77) without them.
add_executable(setplay_promela_models promela_models.cpp)
target_link_libraries(setplay_promela_models PRIVATE setplay_irgen setplay::backends fmt::fmt)
setplay_warnings(setplay_promela_models)
# How many generated playbooks `spin -a` checks per run (the full 1,000 is
# quoted in docs/verification.md).
set(SETPLAY_PROMELA_GENERATED 200 CACHE STRING "generated playbooks whose models spin -a checks")
add_test(NAME verify/models
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/verify_test.py models $<TARGET_FILE:setplaytool>
                 $<TARGET_FILE:setplay_promela_models> ${SETPLAY_PROMELA_GENERATED})
add_test(NAME verify/faults
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/verify_test.py faults $<TARGET_FILE:setplaytool>)
add_test(NAME verify/cli
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/verify_test.py cli $<TARGET_FILE:setplaytool>)
add_test(NAME verify/abstractions
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/verify_test.py abstractions $<TARGET_FILE:setplaytool>)
set_tests_properties(verify/models verify/faults verify/cli verify/abstractions PROPERTIES SKIP_RETURN_CODE 77)
# Each pan run has verify's 60 s limit, but a test that hangs must not eat the
# suite's budget: these bounds are several times what each takes on the
# loaded 2-core machine (most of it is compiling pan.c, once per setplay).
set_tests_properties(verify/faults verify/cli verify/abstractions PROPERTIES TIMEOUT 600)
set_tests_properties(verify/models PROPERTIES TIMEOUT 900)
