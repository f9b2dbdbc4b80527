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
