# `glskin demo rotation --frames 3` writes frames 0000..0002 and their contact sheet, nothing more.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${GLSKIN} demo rotation --frames 3 --size 64x36 --quiet --output ${OUT}/rot_%04d.png
                RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "glskin demo --frames exited with ${code}")
endif()
file(GLOB written ${OUT}/*.png)
list(LENGTH written count)
if(NOT count EQUAL 4 OR NOT EXISTS ${OUT}/rot_0000.png OR NOT EXISTS ${OUT}/rot_0002.png
   OR NOT EXISTS ${OUT}/rot_sheet.png)
  message(FATAL_ERROR "expected rot_0000..0002.png and rot_sheet.png, got: ${written}")
endif()
