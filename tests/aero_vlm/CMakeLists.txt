# Independent check of the cascade coefficients (issue 2, acceptance item 3): a vortex lattice
# with Richardson extrapolation, written from scratch (no code shared with lib/src/aero).
bladerow_add_test(test_aero_vlm
  vlm_special.cpp
  vlm_kernel.cpp
  vlm_lattice.cpp
  test_vlm_special.cpp
  test_vlm_kernel.cpp
  test_vlm_closed_forms.cpp
  test_vlm_vs_default.cpp)
# Under ASan/UBSan the default-vs-lattice comparison runs a subset of the grid
# (BLADEROW_VLM_FULL=1 in the environment restores the full grid).
if(BLADEROW_SANITIZE)
  target_compile_definitions(test_aero_vlm PRIVATE BLADEROW_VLM_REDUCED_GRID)
endif()
