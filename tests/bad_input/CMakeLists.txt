# The bad-input corpus (issue 19, docs/reliability.md): a Qt Test that generates
# damaged images, manifests, parameter files, Π_s tables and databases, and runs
# every srs command over them. Needs only Qt's Core and Test, so the sanitizer
# build (no studio) runs it too.
find_package(Qt6 6.2 REQUIRED COMPONENTS Core Test)
add_executable(bad_input_corpus test_bad_input_corpus.cpp)
set_target_properties(bad_input_corpus PROPERTIES AUTOMOC ON)
target_link_libraries(bad_input_corpus PRIVATE Qt6::Core Qt6::Test opencv_core opencv_imgproc
                                               opencv_imgcodecs)
add_dependencies(bad_input_corpus srs)
srs_test_definitions(bad_input_corpus)
srs_set_warnings(bad_input_corpus)
add_test(NAME bad_input_corpus COMMAND bad_input_corpus)
set_tests_properties(bad_input_corpus PROPERTIES TIMEOUT 1200 LABELS "bad_input;cli")
