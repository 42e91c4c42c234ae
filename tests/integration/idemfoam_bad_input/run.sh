#!/bin/bash
# Bad inputs stop idemFoam with a non-zero exit and a message that names the problem:
#  1. an unknown coupling model type       -> "Unknown couplingModel type" + the valid types
#  2. couplingProperties without 'type'    -> names the keyword 'type'
#  3. Ksl given but no 'rho' in transportProperties -> names 'rho'
#  4. voidfraction outside (0, 1]          -> "voidfraction must lie in (0, 1]"
#  5. prescribed model with a 'to' field outside (0, 1] -> names the fields
#  6. iDEM with an unknown transport      -> names it and the accepted ones (before any wait)
source "$(dirname "$0")/../idemfoam_lib/common.sh"
source "$IDEM_TEST_LIB/channel.sh"
fail=0
expect_failure() {   # name pattern...  (case already prepared in $SCRATCH/name)
    local name="$1"; shift
    local c="$SCRATCH/$name"
    if (cd "$c" && "$IDEMFOAM" > log 2>&1); then
        echo "FAIL $name: idemFoam exited 0"; fail=1; return
    fi
    for pat in "$@"; do
        if ! grep -q -- "$pat" "$c/log"; then
            echo "FAIL $name: message lacks '$pat'; log tail:"; tail -n 15 "$c/log"; fail=1; return
        fi
    done
    echo "ok   $name: non-zero exit, message has: $*"
}
prepare() { make_channel "$SCRATCH/$1" 10; (cd "$SCRATCH/$1" && blockMesh > log.blockMesh 2>&1); }
cp_dict() { echo "FoamFile { version 2.0; format ascii; class dictionary; object couplingProperties; }" > "$1"; }

prepare unknown_type
cp_dict "$SCRATCH/unknown_type/constant/couplingProperties"
echo "type nonsense;" >> "$SCRATCH/unknown_type/constant/couplingProperties"
expect_failure unknown_type "Unknown couplingModel type nonsense" "none" "prescribed"

prepare missing_type
cp_dict "$SCRATCH/missing_type/constant/couplingProperties"
echo "noneCoeffs {}" >> "$SCRATCH/missing_type/constant/couplingProperties"
expect_failure missing_type "Entry 'type' not found"

prepare missing_rho
sed -i '/^rho /d' "$SCRATCH/missing_rho/constant/transportProperties"
scalar_field "$SCRATCH/missing_rho/0/Ksl" Ksl "[1 -3 -1 0 0 0 0]" "uniform 10"
expect_failure missing_rho "Entry 'rho' not found"

prepare bad_voidfraction
scalar_field "$SCRATCH/bad_voidfraction/0/voidfraction" voidfraction "[0 0 0 0 0 0 0]" "uniform 1.5"
expect_failure bad_voidfraction "voidfraction must lie in (0, 1]"

prepare bad_prescribed
c="$SCRATCH/bad_prescribed"
scalar_field "$c/0/voidfractionFrom" voidfractionFrom "[0 0 0 0 0 0 0]" "uniform 1"
scalar_field "$c/0/voidfractionTo" voidfractionTo "[0 0 0 0 0 0 0]" "uniform 0"
cp_dict "$c/constant/couplingProperties"
echo "type prescribed; prescribedCoeffs { weight constant 1; }" >> "$c/constant/couplingProperties"
expect_failure bad_prescribed "voidfractionFrom and voidfractionTo must lie in (0, 1]"

prepare bad_transport
c="$SCRATCH/bad_transport"
cp_dict "$c/constant/couplingProperties"
echo "type iDEM; iDEMCoeffs { transport rdma; voidFractionModel { type centre; } dragModel { type HuilinGidaspow; } area sphere; }" >> "$c/constant/couplingProperties"
expect_failure bad_transport "iDEM: 'transport rdma': unknown transport 'rdma'; accepted: shm mpi"

[ "$fail" = 0 ] || exit 1
echo "PASS: bad inputs are refused with a clear message"
