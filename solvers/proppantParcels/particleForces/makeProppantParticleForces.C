/*---------------------------------------------------------------------------*\
    proppant-harness: our particle forces, registered for the MP-PIC cloud so
    that kinematicCloudProperties can select them by name.
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "basicKinematicMPPICCloud.H"
#include "WallDampingForce.H"
#include "PackingBarrierForce.H"
#include "ParticleStressForce.H"
#include "SuspensionBuoyancyForce.H"

namespace Foam
{
    typedef basicKinematicMPPICCloud::kinematicCloudType proppantCloudType;

    defineNamedTemplateTypeNameAndDebug(WallDampingForce<proppantCloudType>, 0);
    ParticleForce<proppantCloudType>::
        adddictionaryConstructorToTable<WallDampingForce<proppantCloudType>>
        addWallDampingForceToTable_;

    defineNamedTemplateTypeNameAndDebug(PackingBarrierForce<proppantCloudType>, 0);
    ParticleForce<proppantCloudType>::
        adddictionaryConstructorToTable<PackingBarrierForce<proppantCloudType>>
        addPackingBarrierForceToTable_;

    defineNamedTemplateTypeNameAndDebug(ParticleStressForce<proppantCloudType>, 0);
    ParticleForce<proppantCloudType>::
        adddictionaryConstructorToTable<ParticleStressForce<proppantCloudType>>
        addParticleStressForceToTable_;

    defineNamedTemplateTypeNameAndDebug
    (
        SuspensionBuoyancyForce<proppantCloudType>, 0
    );
    ParticleForce<proppantCloudType>::
        adddictionaryConstructorToTable
        <
            SuspensionBuoyancyForce<proppantCloudType>
        >
        addSuspensionBuoyancyForceToTable_;
}

// ************************************************************************* //
