/*---------------------------------------------------------------------------*\
    proppant-harness: the particle fraction field our particle forces read.
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    particleStress and packingBarrier read the particle volume fraction from
    the mesh (coefficient `fraction`, default particleFraction), the same
    field the fluid equations take alpha_p from, so that stress, barrier
    and fluid see one fraction. fracturePICFoam registers and updates it
    (particleFractionField) before the cloud's forces cache their fields.

\*---------------------------------------------------------------------------*/

#ifndef particleFractionLookup_H
#define particleFractionLookup_H

#include "volFields.H"

namespace Foam
{

//- The particle fraction field of that name on the mesh; a FatalError names
//  the force that needs it when it is missing
inline const volScalarField& lookupParticleFraction
(
    const fvMesh& mesh,
    const word& name,
    const word& force
)
{
    const volScalarField* fieldPtr = mesh.findObject<volScalarField>(name);
    if (!fieldPtr)
    {
        FatalErrorInFunction
            << force << ": no particle fraction field '" << name << "' on the"
            << " mesh. The solver registers it (fracturePICFoam: "
            << "particleFraction); the force's coefficient 'fraction' names it"
            << exit(FatalError);
    }
    return *fieldPtr;
}

} // End namespace Foam

#endif
