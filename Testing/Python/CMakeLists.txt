# Python tests, each run by the interpreters a user has: Debian's /usr/bin/python3 (python3-paraview),
# pvpython and pvbatch. The build tree's package dir goes on PYTHONPATH; ctest is run under Xvfb.
find_program(POLYCUBE_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
find_program(POLYCUBE_PVPYTHON NAMES pvpython REQUIRED)
find_program(POLYCUBE_PVBATCH NAMES pvbatch REQUIRED)

set(POLYCUBE_PYTHON_TEST_ENV
  "PYTHONPATH=${POLYCUBE_PYTHON_DIR}:${CMAKE_CURRENT_SOURCE_DIR}"
  "POLYCUBE_DATA_DIR=${POLYCUBE_DATA_DIR}"
  "POLYCUBE_MESH_DIR=${POLYCUBE_MESH_DIR}"
  "POLYCUBE_PLUGIN_FILE=${POLYCUBE_PLUGIN_FILE}"
  "POLYCUBE_BASELINE_DIR=${PROJECT_SOURCE_DIR}/Testing/Data/Baseline"
  "POLYCUBE_TEST_OUTPUT_DIR=${CMAKE_BINARY_DIR}/Testing/Output"
  "PYTHONDONTWRITEBYTECODE=1"
  "BUILD_DIR=${CMAKE_BINARY_DIR}")
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Output")

# polycube_python_test(<name> <script> <interpreter>... [LABELS ...])
function(polycube_python_test name script)
  cmake_parse_arguments(arg "" "" "INTERPRETERS;LABELS" ${ARGN})
  foreach(interpreter IN LISTS arg_INTERPRETERS)
    get_filename_component(tag "${interpreter}" NAME)
    add_test(NAME "${tag}.${name}"
      COMMAND "${interpreter}" "${CMAKE_CURRENT_SOURCE_DIR}/${script}")
    set_tests_properties("${tag}.${name}" PROPERTIES
      ENVIRONMENT "${POLYCUBE_PYTHON_TEST_ENV}"
      LABELS "python;${arg_LABELS}"
      TIMEOUT 600)
  endforeach()
endfunction()

polycube_python_test(filters test_filters.py
  INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}" "${POLYCUBE_PVPYTHON}")
polycube_python_test(plugin test_plugin.py
  INTERPRETERS "${POLYCUBE_PVPYTHON}" "${POLYCUBE_PVBATCH}" "${POLYCUBE_SYSTEM_PYTHON}")
polycube_python_test(image.bunny_faces test_image_bunny_faces.py
  INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}" LABELS "image")
polycube_python_test(parameters test_parameters.py INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}")
polycube_python_test(install test_install.py INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}" LABELS "install")
polycube_python_test(quad_grid test_quad_grid.py INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}")
polycube_python_test(layout_transfer test_layout_transfer.py INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}")
polycube_python_test(hex_transfer test_hex_transfer.py INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}")
polycube_python_test(hex_grid test_hex_grid.py INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}" "${POLYCUBE_PVPYTHON}")
polycube_python_test(counts test_counts.py INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}" LABELS "counts")
polycube_python_test(image.bunny_layout test_image_bunny_layout.py
  INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}" LABELS "image")
polycube_python_test(cli test_cli.py INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}" LABELS "cli")

# Solver cross-check against SCIP and Gurobi, in the reference virtual environment (scripts/setup-venv.sh,
# created by scripts/build.sh).
set(POLYCUBE_REFERENCE_PYTHON "${CMAKE_BINARY_DIR}/venv/bin/python" CACHE FILEPATH
  "Python of the virtual environment with pyscipopt and gurobipy")
add_test(NAME reference.solver_vs_scip_gurobi
  COMMAND "${POLYCUBE_REFERENCE_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/test_solver_vs_reference.py")
set_tests_properties(reference.solver_vs_scip_gurobi PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR};POLYCUBE_SOLVE=$<TARGET_FILE:polycube-solve>;POLYCUBE_MODEL_DIR=${CMAKE_BINARY_DIR}/Testing/Models"
  LABELS "solver;reference" TIMEOUT 3600)
polycube_python_test(voronoi_dummies test_voronoi_dummies.py INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}" LABELS "image")
polycube_python_test(image.bunny_before_after test_image_bunny_after.py
  INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}" LABELS "image")
polycube_python_test(image.model_layout test_image_model_layout.py
  INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}" LABELS "image")

# The thesis method's LP models of every Data polycube (with the objectives it reports), re-solved by the
# reference solvers in reference.solver_vs_scip_gurobi.
file(GLOB polycube_data_models RELATIVE "${POLYCUBE_DATA_DIR}" "${POLYCUBE_DATA_DIR}/*.obj")
foreach(file IN LISTS polycube_data_models)
  get_filename_component(model "${file}" NAME_WE)
  add_test(NAME models.${model}
    COMMAND "${PROJECT_SOURCE_DIR}/polycube-layout" "${POLYCUBE_DATA_DIR}/${file}"
      -o "${CMAKE_BINARY_DIR}/Testing/Models/${model}" --method thesis
      --save-models "${CMAKE_BINARY_DIR}/Testing/Models/${model}"
      --no-pictures -q)
  set_tests_properties(models.${model} PROPERTIES FIXTURES_SETUP alignment_models
    ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR}" LABELS "solver" TIMEOUT 600)
endforeach()
set_tests_properties(reference.solver_vs_scip_gurobi PROPERTIES FIXTURES_REQUIRED alignment_models)
polycube_python_test(bad_inputs test_bad_inputs.py INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}" LABELS "bad")

# The real ParaView GUI under Xvfb: plugin from PV_PLUGIN_PATH, the pipeline macro, patch count, screenshot.
find_program(POLYCUBE_PARAVIEW NAMES paraview REQUIRED)
polycube_python_test(gui_smoke test_gui_smoke.py INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}" LABELS "gui;image")
set_property(TEST python3.gui_smoke APPEND PROPERTY ENVIRONMENT "POLYCUBE_PARAVIEW=${POLYCUBE_PARAVIEW}")

# ParaView's client-server engine: a pvserver on a free local port, pvpython as the client.
find_program(POLYCUBE_PVSERVER NAMES pvserver REQUIRED)
polycube_python_test(pvserver test_pvserver.py INTERPRETERS "${POLYCUBE_PVPYTHON}" LABELS "pvserver")
set_property(TEST pvpython.pvserver APPEND PROPERTY ENVIRONMENT "POLYCUBE_PVSERVER=${POLYCUBE_PVSERVER}")

# The layering of the core, file and folder sizes, commit subjects (the tree itself, no build needed).
polycube_python_test(repository test_repository.py INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}" LABELS "house")
polycube_python_test(polycube_map test_polycube_map.py INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}" "${POLYCUBE_PVPYTHON}")
polycube_python_test(batch test_batch.py INTERPRETERS "${POLYCUBE_SYSTEM_PYTHON}" LABELS "cli;batch")
