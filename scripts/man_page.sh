#!/usr/bin/env bash
# Writes hexdom's man page (troff) from its own help: `man_page.sh BIN OUT`. The synopsis and the options are
# hexdom's --help and each subcommand's, so the page cannot drift from the tool.
set -euo pipefail
bin=$1
out=$2
version=$("$bin" --version | head -1)
# Backslashes and leading dots or quotes would be troff commands.
quote() { sed -e "s#$bin#hexdom#g" -e 's/\\/\\e/g' -e 's/^\([.'"'"']\)/\\\&\1/'; }
{
  echo ".TH HEXDOM 1 \"\" \"$version\" \"User Commands\""
  echo ".SH NAME"
  echo "hexdom \\- hex-dominant volume meshes from closed surfaces and CAD models"
  echo ".SH SYNOPSIS"
  echo ".B hexdom"
  echo "[\\fB\\-q\\fR] [\\fB\\-v\\fR] [\\fB\\-\\-threads\\fR \\fIN\\fR] \\fICOMMAND\\fR [\\fIOPTIONS\\fR] \\fIINPUT\\fR"
  echo ".SH DESCRIPTION"
  echo ".nf"
  "$bin" --help | quote
  echo ".fi"
  for sub in check stats mesh surface compare field recombine; do
    echo ".SH \"hexdom $sub\""
    echo ".nf"
    "$bin" "$sub" --help | quote
    echo ".fi"
  done
  echo ".SH EXIT STATUS"
  echo "0 success, 1 internal error, 2 usage, 3 unreadable input, 4 invalid geometry, 5 meshing failed,"
  echo "6 output not written, 64 not implemented yet (docs/cli.md)."
  echo ".SH VERSION"
  "$bin" --version | quote
} > "$out.tmp"
mv "$out.tmp" "$out"
