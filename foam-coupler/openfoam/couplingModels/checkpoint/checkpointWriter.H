/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::checkpointWriter

Description
    The CFD part of a coupled checkpoint (docs/idem-run.md, "Checkpoints";
    the layout is foam-coupler/exchange's idem/exchange/checkpoint.h): at the
    end of every time step whose time index k is a multiple of the plan's
    interval, every fields OpenFOAM would write at a write time (the
    AUTO_WRITE objects of the mesh: U, p, phi, voidfraction, the turbulence
    fields, old-time levels a ddt scheme registered for writing) goes in
    binary, so that a resume reads the same bits, into
    DIR/ckpt.<k>/cfd.tmp/[processorN/]<time>/ with uniform/time; then the
    master commits the part (fsync, MANIFEST, rename). The plan comes from
    IDEM_CHECKPOINT_EVERY and IDEM_CHECKPOINT_DIR, set by idem-run.

SourceFiles
    checkpointWriter.C

\*---------------------------------------------------------------------------*/

#ifndef idem_checkpointWriter_H
#define idem_checkpointWriter_H

#include "fvMesh.H"
#include "couplingModel.H"

namespace Foam
{
namespace idem
{

class checkpointWriter
{
    const fvMesh& mesh_;
    //- Time steps between checkpoints (0: none) and where they go
    label every_;
    fileName dir_;

    //- Writes this rank's fields of the current time into timeDir
    void writeFields(const fileName& timeDir) const;

public:

    explicit checkpointWriter(const fvMesh& mesh);

    //- At the end of a time step: the checkpoint if one is due (the fields, and what the
    //  coupling model adds: couplingModel::writeState)
    void write(const couplingModel& coupling) const;
};

} // End namespace idem
} // End namespace Foam

#endif
