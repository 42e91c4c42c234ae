#!/bin/sh
# stamp.sh FILE LABEL: appends "LABEL <epoch seconds>" to FILE (wall-clock marks of the stages;
# LIGGGHTS 3.8 scripts have no clock of their own).
echo "$2 $(date +%s.%N)" >> "$1"
