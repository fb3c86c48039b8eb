# docs/flight_results.md (and any generated text of docs/ and README.md) is what its generator
# makes from the inputs in docs/data/, and the check fails on a figure edited by hand.
add_test(NAME docs.generated_texts_are_current COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_check_test.sh
                                                      ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.generated_texts_are_current PROPERTIES TIMEOUT 120)

# docs/formats.md's "Scenario files" lists exactly the keys the scenario reader accepts (the
# reader's own unknown-key errors say which).
add_test(NAME docs.scenario_format_documented
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scenario_format_test.py $<TARGET_FILE:c3to> ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.scenario_format_documented PROPERTIES ENVIRONMENT "C3TO_PLUGIN_PATH=" TIMEOUT 120)
