# DEM validation against theory (issue 3): the modified MSDEM within the issue's tolerance, the
# original's deviation printed for the record (doc/validation.md "DEM validation runs").
# BallBowl2D: trajectory RMS error below 1 % of R over 0-1.8 s at dp = 0.005 (the case's default
# dp 0.01 gives 1.55 %, see the convergence table); the original at dp = 0.01 (its step is capped
# by CFL h/c0, so it needs about three times as many steps).
add_test(NAME dem.validation.BallBowl2D
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/check_dem_case.sh $<TARGET_FILE:gencase>
                 $<TARGET_FILE:blocksph> ${PROJECT_SOURCE_DIR} BallBowl2D 0.005 0.01 1.0
                 ${PROJECT_BINARY_DIR}/test_work/dem/BallBowl2D)
set_tests_properties(dem.validation.BallBowl2D PROPERTIES TIMEOUT 300)
