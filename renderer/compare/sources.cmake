target_sources(versor_compare PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/channel_set.cpp ${CMAKE_CURRENT_LIST_DIR}/channel_set.h
    ${CMAKE_CURRENT_LIST_DIR}/comparison.cpp ${CMAKE_CURRENT_LIST_DIR}/comparison.h
    ${CMAKE_CURRENT_LIST_DIR}/heat_map.cpp ${CMAKE_CURRENT_LIST_DIR}/heat_map.h
    ${CMAKE_CURRENT_LIST_DIR}/html_report.cpp ${CMAKE_CURRENT_LIST_DIR}/html_report.h
    ${CMAKE_CURRENT_LIST_DIR}/image_metrics.cpp ${CMAKE_CURRENT_LIST_DIR}/image_metrics.h
    ${CMAKE_CURRENT_LIST_DIR}/input_pairing.cpp ${CMAKE_CURRENT_LIST_DIR}/input_pairing.h
    ${CMAKE_CURRENT_LIST_DIR}/json_report.cpp ${CMAKE_CURRENT_LIST_DIR}/json_report.h
    ${CMAKE_CURRENT_LIST_DIR}/statistical_test.cpp ${CMAKE_CURRENT_LIST_DIR}/statistical_test.h
    ${CMAKE_CURRENT_LIST_DIR}/text_report.cpp ${CMAKE_CURRENT_LIST_DIR}/text_report.h
    ${CMAKE_CURRENT_LIST_DIR}/thresholds.cpp ${CMAKE_CURRENT_LIST_DIR}/thresholds.h
    ${CMAKE_CURRENT_LIST_DIR}/thumbnail.cpp ${CMAKE_CURRENT_LIST_DIR}/thumbnail.h
)
# The JSON report; OpenEXR (header attributes) and libpng (thumbnails) come with the image module.
target_link_libraries(versor_compare PUBLIC nlohmann_json::nlohmann_json)
