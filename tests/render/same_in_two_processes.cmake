# Renders SCENE twice with `sylva render` in two processes at the same animation time (FRAMES frames of
# TIME_STEP seconds) and fails unless the PNGs are byte-identical: the wind's time comes from the
# frame count and step, never a clock. Run by ctest (tests/render/CMakeLists.txt).
foreach(run a b)
  execute_process(COMMAND ${SYLVA} render ${SCENE} -o ${OUT}/two_process_${run}.png --width 320 --height 180
                          --frames ${FRAMES} --time-step ${TIME_STEP} --validate
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "sylva render failed (${rc}): ${err}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/two_process_a.png ${OUT}/two_process_b.png
                RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "two processes rendered ${SCENE} at the same time differently")
endif()
