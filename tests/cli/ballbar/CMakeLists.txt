# Golden-file tests of `contourlab-cli ballbar` (issue 14). Regenerate with
#   CONTOURLAB_UPDATE_GOLDEN=1 ctest -R cli.ballbar
# and review the diff. Cases run in this folder with relative names.
set(c cases)

# A small two-direction test: the figures and the ranked diagnosis on stdout.
contourlab_cli_golden(NAME ballbar.small ARGS ballbar ${c}/small.json --out @OUT@
  STDOUT golden/small.md)

# Bad input: one located line, exit 2, nothing written.
foreach(bad line arc_270 radius_zero twice yz_no_z)
  contourlab_cli_golden(NAME ballbar.${bad} ARGS ballbar ${c}/${bad}.json --out @OUT@/res EXIT 2
    STDOUT golden/empty.txt STDERR golden/${bad}.err ABSENT res)
endforeach()
contourlab_cli_golden(NAME ballbar.no_out ARGS ballbar ${c}/small.json EXIT 2 STDERR golden/no_out.err)

# Captures (SPEC section 10): a recording of both directions one after the other, cut
# at its reversal. The recording is a circle of R 10 mm whose actual positions are
# 2 um outside and carry x += 1e-4 y: squareness 100 um/m, G = alpha R = 1 um,
# radius error 2 um, feed 0.5 deg per 10 ms = 8.727 mm/s. With or without its path.
foreach(cap capture_two capture_two_path)
  contourlab_cli_golden(NAME ballbar.${cap} ARGS ballbar ${c}/${cap}.json --out @OUT@/res
    STDOUT golden/capture_two.md
    VALUES "res/ballbar.json|/diagnostics/squareness_um_per_m|100|1e-3"
           "res/ballbar.json|/G_b_um|1|1e-3"
           "res/ballbar.json|/diagnostics/radius_error_um|2|1e-3"
           "res/ballbar.json|/feed_mm_s|8.72664626|1e-6")
endforeach()
# Bad captures: a cw run of 270 deg (located at the data line where it starts),
# commanded positions on a line, a path of radius 0.
foreach(bad capture_270 capture_line capture_radius_zero)
  contourlab_cli_golden(NAME ballbar.${bad} ARGS ballbar ${c}/${bad}.json --out @OUT@/res EXIT 2
    STDOUT golden/empty.txt STDERR golden/${bad}.err ABSENT res)
endforeach()

# Round trip: `run` of the combined preset writes trace.csv; re-read as a capture
# (format "trace") it gives the diagnosis of `ballbar` on the preset itself.
add_test(NAME cli.ballbar.capture_round_trip
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:contourlab-cli> -DCHECK=$<TARGET_FILE:cli_value_check>
          -DPRESET=${PROJECT_SOURCE_DIR}/resources/scenarios/ballbar/combined.json
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/round_trip -P ${CMAKE_CURRENT_SOURCE_DIR}/round_trip.cmake)
set_tests_properties(cli.ballbar.capture_round_trip PROPERTIES LABELS cli)

# ballbar.pdf (built with the GUI's Qt): one A4 page with the figures of ballbar.json.
if(CONTOURLAB_BUILD_GUI)
  add_test(NAME cli.ballbar.pdf
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:contourlab-cli> -DCHECK=$<TARGET_FILE:cli_value_check>
            -DSCENARIO=${PROJECT_SOURCE_DIR}/resources/scenarios/ballbar/combined.json
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/pdf -P ${CMAKE_CURRENT_SOURCE_DIR}/pdf_check.cmake)
  set_tests_properties(cli.ballbar.pdf PROPERTIES LABELS cli)
endif()
