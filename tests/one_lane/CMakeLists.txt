# The one-lane build: the renderer configured with VERSOR_ONE_LANE_ONLY (no eight-lane code, as
# on a processor without x86 intrinsics) must compile and render the same images, to the bit,
# as this build. It builds the `versor` program in a folder of its own, so it takes minutes:
# label one_lane (part of the default run; `ctest -LE one_lane` leaves it out).
add_test(NAME one_lane.builds_and_renders_the_same_images
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build_and_compare.sh ${PROJECT_SOURCE_DIR}
            ${CMAKE_BINARY_DIR}/one-lane $<TARGET_FILE:versor> ${CMAKE_GENERATOR})
# COST: started first, so that its build overlaps the other tests instead of coming after them.
set_tests_properties(one_lane.builds_and_renders_the_same_images PROPERTIES LABELS one_lane TIMEOUT 1800 COST 10000)
