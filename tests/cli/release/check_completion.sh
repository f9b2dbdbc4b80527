#!/usr/bin/env bash
# The generated bash completion of contourlab-cli: it parses (bash -n), offers the
# commands of the program's own table for a prefix, options and option values, and
# every option it offers is one the program accepts (the table and the parsers of
# app/cli/cmd_*.cpp could drift apart otherwise).
#   check_completion.sh COMPLETION CLI
set -u
comp="$1" cli="$2"
fail=0
err() { echo "FAIL: $*"; fail=1; }

bash -n "$comp" || { echo "FAIL: bash -n $comp"; exit 1; }
# shellcheck disable=SC1090
source "$comp"
complete -p contourlab-cli >/dev/null || err "no completion registered for contourlab-cli"

# complete WORD... : COMPREPLY for the command line "contourlab-cli WORD..." with the
# cursor on the last word, sorted, one line.
complete_words() {
  COMP_WORDS=(contourlab-cli "$@")
  COMP_CWORD=$#
  COMPREPLY=()
  _contourlab_cli
  printf '%s\n' "${COMPREPLY[@]}" | sort | tr '\n' ' ' | sed 's/ $//'
}
expect() {  # expect "WANTED" WORD...
  local want="$1"; shift
  local got; got="$(complete_words "$@")"
  [ "$got" = "$want" ] || err "contourlab-cli $*<TAB>: got '$got', want '$want'"
}

table="$("$cli" --commands)" || { echo "FAIL: $cli --commands"; exit 1; }
b_cmds="$(printf '%s\n' "$table" | cut -f1 | grep '^b' | sort | tr '\n' ' ' | sed 's/ $//')"
[ -n "$b_cmds" ] || err "the command table has no b-command"
[[ " $b_cmds " == *" ballbar "* ]] || err "ballbar is not in the table"
expect "$b_cmds" b
expect "identify" ide
expect "--out" run --o
expect "--no-trace" run s.json --no
expect "mass_friction second_order type1" identify c.json --plant ""
expect "fit forces identify" cutting ""
expect "linuxcnc" export l
expect "x y z" export linuxcnc s.json --axis ""
expect "scenario" docs ""
expect "ballbar" help bal

# Every option of every row is accepted by the program's parser: it may complain about
# the missing file or a bad value, but never "unknown option". Commands with
# sub-command words pass if one of the words takes the option.
while IFS=$'\t' read -r name _synopsis _summary words options; do
  words="- $words"  # the command alone, then with each of its words
  for o in $options; do
    opt="${o%%=*}"
    ok=0
    for w in $words; do
      args=()
      [ "$w" = "-" ] || args+=("$w")
      args+=("$opt")
      [ "$o" = "$opt" ] || args+=("1")
      out="$("$cli" "$name" "${args[@]}" 2>&1 </dev/null)"
      if ! printf '%s' "$out" | grep -q "unknown option"; then ok=1; break; fi
    done
    [ "$ok" = 1 ] || err "contourlab-cli $name: the table offers $opt, the program refuses it: $out"
  done
done <<<"$table"

[ "$fail" = 0 ] && echo "completion: ok"
exit $fail
