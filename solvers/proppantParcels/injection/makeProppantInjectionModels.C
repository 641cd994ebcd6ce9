/*---------------------------------------------------------------------------*\
    proppant-harness: our injection models, registered for the MP-PIC cloud
    so that kinematicCloudProperties can select them by name.
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "basicKinematicMPPICCloud.H"
#include "PortInjection.H"
#include "ProppantManualInjection.H"

namespace Foam
{
    typedef basicKinematicMPPICCloud::kinematicCloudType proppantCloudType;

    defineNamedTemplateTypeNameAndDebug(PortInjection<proppantCloudType>, 0);
    InjectionModel<proppantCloudType>::
        adddictionaryConstructorToTable<PortInjection<proppantCloudType>>
        addPortInjectionToTable_;

    defineNamedTemplateTypeNameAndDebug
    (
        ProppantManualInjection<proppantCloudType>, 0
    );
    InjectionModel<proppantCloudType>::
        adddictionaryConstructorToTable
        <
            ProppantManualInjection<proppantCloudType>
        >
        addProppantManualInjectionToTable_;
}

// ************************************************************************* //
