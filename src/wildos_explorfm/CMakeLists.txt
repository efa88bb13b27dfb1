cmake_minimum_required(VERSION 3.16)
project(wildos_explorfm)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib message_filters geometry_msgs sensor_msgs std_msgs tf2_ros wildos_msgs wildos_core
  dynamic_reconfigure)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Torch REQUIRED)
find_package(nlohmann_json REQUIRED)

# The Python package wildos_explorfm (src/wildos_explorfm: training, export, calibration,
# evaluation); catkin requires this before catkin_package().
catkin_python_setup()

# Live tuning (rqt_reconfigure, dynparam): ExplorfmConfig.h
generate_dynamic_reconfigure_options(cfg/Explorfm.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES wildos_explorfm_core
  CATKIN_DEPENDS roscpp nodelet message_filters geometry_msgs sensor_msgs std_msgs tf2_ros wildos_msgs wildos_core
                 dynamic_reconfigure
)

include_directories(include ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# ROS-free core. libtorch only in explorfm.cpp, its headers as SYSTEM (no warnings from them).
add_library(wildos_explorfm_core src/explorfm.cpp src/minilm_encoder.cpp src/wordpiece_tokenizer.cpp src/model_info.cpp
  src/text_encoder.cpp src/similarity.cpp src/trained_vocabulary.cpp src/explorfm_reconfigure.cpp)
target_include_directories(wildos_explorfm_core SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
target_link_libraries(wildos_explorfm_core ${TORCH_LIBRARIES} ${OpenCV_LIBS} nlohmann_json::nlohmann_json
  ${wildos_core_LIBRARIES})

add_library(wildos_explorfm_nodelet src/explorfm_nodelet.cpp src/image_conversion.cpp src/vision_visualisation.cpp
  src/memory_feed.cpp)
target_link_libraries(wildos_explorfm_nodelet wildos_explorfm_core ${catkin_LIBRARIES} ${OpenCV_LIBS})
add_dependencies(wildos_explorfm_nodelet ${catkin_EXPORTED_TARGETS} ${PROJECT_NAME}_gencfg)

find_package(benchmark REQUIRED)
add_executable(explorfm_benchmark bench/explorfm_benchmark.cpp)
target_link_libraries(explorfm_benchmark wildos_explorfm_core benchmark::benchmark)

# Offline retrospective query on a saved graph's visual memory (./wildos memory).
add_executable(memory_query tools/memory_query.cpp)
target_link_libraries(memory_query wildos_explorfm_core nlohmann_json::nlohmann_json)
target_compile_definitions(memory_query PRIVATE
  DEFAULT_TABLE="${CMAKE_CURRENT_SOURCE_DIR}/models/explorfm_lite_table.json")

# Training data from the simulator's procedural worlds (only the tool links wildos_sim).
find_package(wildos_sim REQUIRED)
add_executable(render_dataset tools/render_dataset.cpp)
target_include_directories(render_dataset PRIVATE ${wildos_sim_INCLUDE_DIRS})
target_link_libraries(render_dataset ${wildos_sim_LIBRARIES} ${OpenCV_LIBS})
if(TARGET wildos_sim_core)  # one catkin_make workspace: build the simulator first
  add_dependencies(render_dataset wildos_sim_core)
endif()

install(TARGETS wildos_explorfm_core wildos_explorfm_nodelet render_dataset explorfm_benchmark memory_query
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config launch models DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
# The user's tools (train, evaluate, export a real model, re-export, calibrate tau_sim, tables): thin
# scripts over the package, which catkin_python_setup() installs.
catkin_install_python(PROGRAMS scripts/train_explorfm.py scripts/eval_explorfm.py scripts/export_radio.py
  scripts/reexport_explorfm.py scripts/calibrate_tau_sim.py scripts/write_embedding_table.py scripts/export_minilm.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Tiny models of the contract (and broken ones), made by Debian's python3-torch at build time.
  set(TEST_MODELS ${CMAKE_CURRENT_BINARY_DIR}/test_models)
  # The build runs the scripts with the package from the source tree (no devel environment here).
  set(PY ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/src /usr/bin/python3)
  file(GLOB PY_PACKAGE ${CMAKE_CURRENT_SOURCE_DIR}/src/wildos_explorfm/*.py)
  add_custom_command(OUTPUT ${TEST_MODELS}/tiny_explorfm.pt
    COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/make_test_models.py --out ${TEST_MODELS}
    DEPENDS scripts/make_test_models.py ${PY_PACKAGE}
    COMMENT "tiny ExploRFM test models")
  # A tiny random MiniLM (2 layers, 16-d) over the tokenizer test's vocabulary, with the
  # embeddings Python gives for two phrases.
  add_custom_command(OUTPUT ${TEST_MODELS}/tiny_minilm.pt
    COMMAND ${CMAKE_COMMAND} -E make_directory ${TEST_MODELS}
    COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/export_minilm.py --out ${TEST_MODELS}/tiny_minilm.pt
      --tiny-vocab ${CMAKE_CURRENT_SOURCE_DIR}/test/data/wordpiece_reference.json
      --reference "water tank" "a tree-lined dirt road"
    DEPENDS scripts/export_minilm.py ${PY_PACKAGE} test/data/wordpiece_reference.json
    COMMENT "tiny MiniLM test encoder" VERBATIM)
  # A random ViT of C-RADIO-v3-B's shape (D = 1152) through export_radio, as a user's real model.
  add_custom_command(OUTPUT ${TEST_MODELS}/tiny_radio.pt ${TEST_MODELS}/tiny_radio_table.json
    COMMAND ${CMAKE_COMMAND} -E make_directory ${TEST_MODELS}
    COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tiny_radio.py --out ${TEST_MODELS}/tiny_radio.pt
      --table-out ${TEST_MODELS}/tiny_radio_table.json
    DEPENDS scripts/tiny_radio.py ${PY_PACKAGE}
    COMMENT "tiny RADIO-shaped ExploRFM through export_radio.py" VERBATIM)
  # Models whose faults libtorch reports with its own exceptions, made with libtorch itself
  # (a test-only executable: built for the tests, never run as one).
  catkin_add_executable_with_gtest(make_faulty_models test/make_faulty_models.cpp EXCLUDE_FROM_ALL)
  target_include_directories(make_faulty_models SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
  target_link_libraries(make_faulty_models ${TORCH_LIBRARIES})
  add_custom_command(OUTPUT ${TEST_MODELS}/only_64_wide.pt ${TEST_MODELS}/dict_of_lists.pt
    COMMAND ${CMAKE_COMMAND} -E make_directory ${TEST_MODELS}
    COMMAND $<TARGET_FILE:make_faulty_models> ${TEST_MODELS}
    DEPENDS make_faulty_models
    COMMENT "faulty ExploRFM test models" VERBATIM)
  add_custom_target(explorfm_test_models
    DEPENDS ${TEST_MODELS}/tiny_explorfm.pt ${TEST_MODELS}/tiny_minilm.pt ${TEST_MODELS}/tiny_radio.pt
            ${TEST_MODELS}/only_64_wide.pt ${TEST_MODELS}/dict_of_lists.pt)

  # Python unit tests of the package (test/), with Debian's python3-torch, on the package in the
  # source tree; rosunit writes the JUnit file that ctest's wrapper reads.
  function(explorfm_python_test name)
    set(xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rosunit-${name}.xml)
    catkin_run_tests_target("python" "${name}" "rosunit-${name}.xml" COMMAND
      "env PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/src:$PYTHONPATH /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/${name}.py --gtest_output=xml:${xml}")
  endfunction()
  explorfm_python_test(test_metrics)               # IoU and F1, one definition for evaluation and calibration
  explorfm_python_test(test_export_radio)          # the real model's export path on that ViT
  explorfm_python_test(test_calibrate_tau_sim)     # tau_sim's calibration on made-up features
  explorfm_python_test(test_calibrate_head_bias)   # the heads' output biases on made-up heads
  explorfm_python_test(test_explorfm_lite)         # the backbone frozen from construction
  explorfm_python_test(test_inference_form)        # no ConvTranspose2d, the same outputs
  explorfm_python_test(test_reexport_explorfm)     # --out checked before it is written, never --model

  catkin_add_gtest(test_explorfm test/test_explorfm.cpp)
  target_link_libraries(test_explorfm wildos_explorfm_core gtest_main)
  target_compile_definitions(test_explorfm PRIVATE TEST_MODELS="${TEST_MODELS}"
    SHIPPED_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
  add_dependencies(test_explorfm explorfm_test_models)

  catkin_add_gtest(test_text_encoder test/test_text_encoder.cpp)
  target_link_libraries(test_text_encoder wildos_explorfm_core gtest_main)
  target_compile_definitions(test_text_encoder PRIVATE TEST_MODELS="${TEST_MODELS}")
  add_dependencies(test_text_encoder explorfm_test_models)

  catkin_add_gtest(test_wordpiece_tokenizer test/test_wordpiece_tokenizer.cpp)
  target_link_libraries(test_wordpiece_tokenizer wildos_explorfm_core nlohmann_json::nlohmann_json gtest_main)
  target_compile_definitions(test_wordpiece_tokenizer PRIVATE TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")

  catkin_add_gtest(test_minilm_encoder test/test_minilm_encoder.cpp)
  target_link_libraries(test_minilm_encoder wildos_explorfm_core nlohmann_json::nlohmann_json gtest_main)
  target_compile_definitions(test_minilm_encoder PRIVATE TEST_MODELS="${TEST_MODELS}")
  add_dependencies(test_minilm_encoder explorfm_test_models)

  catkin_add_gtest(test_trained_vocabulary test/test_trained_vocabulary.cpp)
  target_link_libraries(test_trained_vocabulary wildos_explorfm_core gtest_main)
  target_compile_definitions(test_trained_vocabulary PRIVATE SHIPPED_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")

  catkin_add_gtest(test_explorfm_reconfigure test/test_explorfm_reconfigure.cpp)
  target_link_libraries(test_explorfm_reconfigure wildos_explorfm_core gtest_main)

  catkin_add_gtest(test_similarity test/test_similarity.cpp)
  target_link_libraries(test_similarity wildos_explorfm_core gtest_main)

  catkin_add_gtest(test_image_conversion test/test_image_conversion.cpp src/image_conversion.cpp)
  target_link_libraries(test_image_conversion ${catkin_LIBRARIES} ${OpenCV_LIBS} gtest_main)

  # The rostest is told where the tiny models are (they live in the build tree).
  catkin_add_executable_with_gtest(test_explorfm_nodelet test/test_explorfm_nodelet.cpp EXCLUDE_FROM_ALL)
  target_link_libraries(test_explorfm_nodelet ${catkin_LIBRARIES})
  add_dependencies(test_explorfm_nodelet explorfm_test_models wildos_explorfm_nodelet ${catkin_EXPORTED_TARGETS})
  set_target_properties(test_explorfm_nodelet PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
  if(TARGET tests)
    add_dependencies(tests test_explorfm_nodelet)
  endif()
  add_rostest(test/explorfm_nodelet.test ARGS test_models:=${TEST_MODELS} DEPENDENCIES test_explorfm_nodelet)
  # tau_sim tuned live (dynamic_reconfigure), on the tiny model.
  catkin_add_executable_with_gtest(test_explorfm_reconfigure_node test/test_explorfm_reconfigure_node.cpp EXCLUDE_FROM_ALL)
  target_link_libraries(test_explorfm_reconfigure_node ${catkin_LIBRARIES})
  add_dependencies(test_explorfm_reconfigure_node explorfm_test_models wildos_explorfm_nodelet ${catkin_EXPORTED_TARGETS})
  set_target_properties(test_explorfm_reconfigure_node PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
  if(TARGET tests)
    add_dependencies(tests test_explorfm_reconfigure_node)
  endif()
  add_rostest(test/reconfigure_explorfm.test ARGS test_models:=${TEST_MODELS} DEPENDENCIES test_explorfm_reconfigure_node)
  # The memory_query tool run as a program (./wildos memory).
  catkin_add_gtest(test_visual_memory_tool test/test_visual_memory_tool.cpp)
  target_link_libraries(test_visual_memory_tool wildos_explorfm_core nlohmann_json::nlohmann_json gtest_main)
  target_compile_definitions(test_visual_memory_tool PRIVATE MEMORY_QUERY_TOOL="$<TARGET_FILE:memory_query>"
    SHIPPED_TABLE="${CMAKE_CURRENT_SOURCE_DIR}/models/explorfm_lite_table.json")
  add_dependencies(test_visual_memory_tool memory_query)
  # The visual memory answers a second query without driving (with the triangulation nodelet).
  catkin_add_executable_with_gtest(test_visual_memory_retrospective test/test_visual_memory_retrospective.cpp
                                   EXCLUDE_FROM_ALL)
  target_link_libraries(test_visual_memory_retrospective ${catkin_LIBRARIES})
  add_dependencies(test_visual_memory_retrospective explorfm_test_models wildos_explorfm_nodelet
                   ${catkin_EXPORTED_TARGETS})
  set_target_properties(test_visual_memory_retrospective PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
  if(TARGET tests)
    add_dependencies(tests test_visual_memory_retrospective)
  endif()
  add_rostest(test/visual_memory_retrospective.test ARGS test_models:=${TEST_MODELS}
              DEPENDENCIES test_visual_memory_retrospective)
endif()
