/*---------------------------------------------------------------------------*\
    proppant-harness: our cloud function objects, registered for the MP-PIC
    cloud so that kinematicCloudProperties can select them by name.
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "basicKinematicMPPICCloud.H"
#include "EscapedMass.H"

namespace Foam
{
    typedef basicKinematicMPPICCloud::kinematicCloudType proppantCloudType;

    defineNamedTemplateTypeNameAndDebug(EscapedMass<proppantCloudType>, 0);
    CloudFunctionObject<proppantCloudType>::
        adddictionaryConstructorToTable<EscapedMass<proppantCloudType>>
        addEscapedMassToTable_;
}

// ************************************************************************* //
