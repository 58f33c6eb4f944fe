# One report of every figure the README quotes, from the tests of this CTest run that
# measured them (fixture rd_figures: the benchmarks here, the image and tick tests of the
# sh2a build), and a check that the README's generated section holds them. Only where one
# CTest run covers the sh2a build too (tests/run-all.sh), since half the figures are its.
if(RD_ALSO_TEST_BUILDS)
    find_package(Python3 REQUIRED COMPONENTS Interpreter)
    rd_add_test(figures-report
        COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_report.py ${RD_FIGURES_DIR}
                --report ${RD_FIGURES_DIR}/report.md --check ${PROJECT_SOURCE_DIR}/README.md)
    set_tests_properties(${RD_TEST_PREFIX}figures-report PROPERTIES FIXTURES_REQUIRED rd_figures)
endif()
