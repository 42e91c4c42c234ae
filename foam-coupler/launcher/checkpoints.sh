# Sourced by idem-run: coupled checkpoints (docs/idem-run.md, "Checkpoints"). The layout and the
# commit of a part are foam-coupler/exchange/include/idem/exchange/checkpoint.h's:
#   DIR/ckpt.<k>/dem/ MANIFEST dem.restart             DIR/ckpt.<k>/cfd/ MANIFEST [processorN/]<time>/
# A checkpoint is complete when both parts have a MANIFEST, their files have the listed sizes,
# and both name the same exchange k at the same coupling time.

mf() { awk -v k="$2" '$1 == k {print $2; exit}' "$1" 2>/dev/null; }  # mf MANIFEST KEY

part_problem() {  # part_problem PARTDIR: why it is not a complete part ("" if it is)
    local d="$1" side; side="$(basename "$1")"
    if [ ! -f "$d/MANIFEST" ]; then
        if [ -d "$d.tmp" ]; then echo "its $side part was cut short while being written ($side.tmp/ only)"
        else echo "it has no $side part"; fi
        return
    fi
    awk '$1 == "file" {print $2, $3}' "$d/MANIFEST" | while read -r size path; do
        actual="$(stat -c %s "$d/$path" 2>/dev/null || echo no)"
        if [ "$actual" != "$size" ]; then echo "$side/$path has $actual bytes, its MANIFEST says $size"; break; fi
    done
}

ckpt_problem() {  # ckpt_problem CKPT: why it is not a complete checkpoint ("" if it is)
    local c="$1" side p a b dt
    for side in dem cfd; do
        p="$(part_problem "$c/$side")"; [ -z "$p" ] || { echo "$p"; return; }
    done
    a="$(mf "$c/dem/MANIFEST" exchange)"; b="$(mf "$c/cfd/MANIFEST" exchange)"
    [ "$a" = "$b" ] || { echo "its DEM part is of exchange $a, its CFD part of exchange $b"; return; }
    a="$(mf "$c/dem/MANIFEST" time)"; b="$(mf "$c/cfd/MANIFEST" time)"; dt="$(mf "$c/cfd/MANIFEST" deltaT)"
    awk -v a="$a" -v b="$b" -v dt="$dt" 'BEGIN {d = a - b; exit !(d > 1e-6 * dt || -d > 1e-6 * dt)}' &&
        echo "its DEM part is at t = $a s, its CFD part at t = $b s"
}

checkpoints_newest_first() { ls -d "$CKPT_DIR"/ckpt.* 2>/dev/null | sort -r; }

newest_complete_checkpoint() {
    local c
    for c in $(checkpoints_newest_first); do [ -z "$(ckpt_problem "$c")" ] && { echo "$c"; return; }; done
}

remove_incomplete_checkpoints() {  # when none is complete: they can never be resumed from
    local c
    for c in $(checkpoints_newest_first); do
        say "removing checkpoint $(basename "$c") of an earlier run: incomplete, $(ckpt_problem "$c")"
        rm -rf "$c"
    done
}

prune_checkpoints() {  # keeps the KEEP newest complete checkpoints and anything newer
    local kept=0 c
    for c in $(checkpoints_newest_first); do
        if [ "$kept" -ge "$KEEP" ]; then rm -rf "$c"; continue; fi
        [ -z "$(ckpt_problem "$c")" ] && kept=$((kept + 1))
    done
}

decomposed_for() {  # decomposed_for N: CFD holds processor0..N-1 with a mesh, and no more
    local i
    [ ! -d "$CFD/processor$1" ] || return 1
    for ((i = 0; i < $1; i++)); do [ -d "$CFD/processor$i/constant/polyMesh" ] || return 1; done
}

ckpt_fail() { echo "idem-run: $*" >&2; exit 2; }

# --checkpoint-every T -> IDEM_CHECKPOINT_EVERY (CFD time steps) and IDEM_CHECKPOINT_DIR for both
# programs; --resume -> the checkpoint to resume from (RESUME_*), or exit 2 saying why not.
plan_checkpoints() {
    CKPT_DIR="${CKPT_DIR:-$CASE/checkpoints}"
    [[ "$CKPT_DIR" = /* ]] || CKPT_DIR="$PWD/$CKPT_DIR"
    local complete=""  # the newest complete checkpoint, for a run that does not --resume
    [ "$RESUME" = 1 ] || complete="$(newest_complete_checkpoint)"
    if [ "$RESUME" = auto ]; then  # --resume-or-start
        if [ -n "$complete" ]; then RESUME=1; else RESUME=0; fi
    fi
    DT_CFD="$(cd "$CFD" && foamDictionary -entry deltaT -value system/controlDict 2>/dev/null)"
    if [ -n "$CKPT_EVERY" ]; then
        local n
        n="$(awk -v t="$CKPT_EVERY" -v dt="$DT_CFD" 'BEGIN {
            if (t !~ /^[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$/ || !(t > 0) || !(dt > 0)) exit 1
            printf "%d", t / dt + 0.5 }')" || ckpt_fail "--checkpoint-every needs a positive time in seconds, got '$CKPT_EVERY'"
        [ "$n" -ge 1 ] || ckpt_fail "--checkpoint-every $CKPT_EVERY is shorter than the CFD time step $DT_CFD s"
        if [ "$RESUME" = 0 ] && [ -n "$(checkpoints_newest_first)" ]; then
            [ -z "$complete" ] ||
                ckpt_fail "$CKPT_DIR holds checkpoints of an earlier run: resume it with --resume, or remove them (rm -r $CKPT_DIR/ckpt.*)"
            remove_incomplete_checkpoints  # nothing to resume from: a run killed before its first was complete
        fi
        mkdir -p "$CKPT_DIR" || ckpt_fail "cannot create the checkpoint directory $CKPT_DIR"
        export IDEM_CHECKPOINT_EVERY="$n" IDEM_CHECKPOINT_DIR="$CKPT_DIR"
        say "checkpoint every $n CFD time steps ($(awk -v n="$n" -v dt="$DT_CFD" 'BEGIN {printf "%g", n * dt}') s) in $CKPT_DIR, keeping $KEEP"
    fi
    [ "$RESUME" = 1 ] && choose_checkpoint
    return 0
}

choose_checkpoint() {
    local c p chosen=""
    [ -d "$CKPT_DIR" ] || ckpt_fail "--resume: no checkpoint directory $CKPT_DIR (a run writes checkpoints with --checkpoint-every T)"
    for c in $(checkpoints_newest_first); do
        p="$(ckpt_problem "$c")"
        if [ -z "$p" ]; then chosen="$c"; break; fi
        say "skipping checkpoint $(basename "$c"): incomplete, $p"
    done
    [ -n "$chosen" ] || ckpt_fail "--resume: no complete checkpoint in $CKPT_DIR"
    local dem="$chosen/dem/MANIFEST" cfd="$chosen/cfd/MANIFEST"
    [ "$(realpath -m "$(mf "$cfd" case)")" = "$(realpath -m "$CFD")" ] || ckpt_fail "--resume: $chosen was written by the case $(mf "$cfd" case), not $CFD"
    [ "$(mf "$cfd" ranks)" = "$NP_CFD" ] || ckpt_fail "--resume: $chosen was written with $(mf "$cfd" ranks) CFD rank(s); resume with -m $(mf "$cfd" ranks) (got $NP_CFD)"
    awk -v a="$(mf "$cfd" deltaT)" -v b="$DT_CFD" 'BEGIN {exit !(a - b > 1e-9 * b || b - a > 1e-9 * b)}' &&
        ckpt_fail "--resume: $chosen has CFD deltaT $(mf "$cfd" deltaT), the case now $DT_CFD"
    # what the interrupted run left after the checkpoint is superseded by the resumed run
    for c in $(checkpoints_newest_first); do [[ "$c" > "$chosen" ]] && rm -rf "$c"; done
    RESUME_EXCHANGE="$(mf "$dem" exchange)"; RESUME_TIME_NAME="$(mf "$cfd" timeName)"; RESUME_TIME="$(mf "$cfd" time)"
    RESUME_RESTART="$chosen/dem/dem.restart"; RESUME_CKPT="$chosen"
    export IDEM_RESUME_EXCHANGE="$RESUME_EXCHANGE"
    say "resuming from $(basename "$chosen"): coupling time $(mf "$cfd" time) s, exchange $RESUME_EXCHANGE, DEM step $(( $(mf "$dem" step) + 1 )) next"
}

# The checkpoint's time directory into the case (each processor's), in binary: what the resumed
# idemFoam reads at its start. An output directory of that time that the interrupted run wrote is
# kept aside and put back by unrestore_cfd_part at the end, which also removes the binary copy
# (the case then holds only what its own writes gave: ascii readers keep working).
RESTORED=()
restore_cfd_part() {
    local src="$RESUME_CKPT/cfd" d
    if [ "$NP_CFD" -gt 1 ]; then
        for d in "$src"/processor*; do restore_time_dir "$d/$RESUME_TIME_NAME" "$CFD/$(basename "$d")/$RESUME_TIME_NAME"; done
    else
        restore_time_dir "$src/$RESUME_TIME_NAME" "$CFD/$RESUME_TIME_NAME"
    fi
}
restore_time_dir() {  # SRC DST
    if [ -e "$2" ]; then rm -rf "$2.before-resume"; mv "$2" "$2.before-resume"; fi
    cp -r "$1" "$2" || ckpt_fail "cannot copy $1 to $2"
    RESTORED+=("$2")
}
unrestore_cfd_part() {
    local d
    for d in "${RESTORED[@]}"; do
        rm -rf "$d"; [ ! -e "$d.before-resume" ] || mv "$d.before-resume" "$d"
    done
    RESTORED=()
}
