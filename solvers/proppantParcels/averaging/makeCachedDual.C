/*---------------------------------------------------------------------------*\
    proppant-harness: registers the cachedDual averaging method for the two
    types MP-PIC averages (scalar, vector).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cachedDual.H"

namespace Foam
{
    // One prototype per type, so each needs its own name on the mesh's
    // registry (defineNamedTemplateTypeNameAndDebug would give both the
    // TypeName of the class)
    defineTemplateTypeNameAndDebugWithName
    (
        dualAveragingPrototype<scalar>, "dualAveragingPrototype<scalar>", 0
    );
    defineTemplateTypeNameAndDebugWithName
    (
        dualAveragingPrototype<vector>, "dualAveragingPrototype<vector>", 0
    );

    defineNamedTemplateTypeNameAndDebug(cachedDual<scalar>, 0);
    AveragingMethod<scalar>::adddictionaryConstructorToTable<cachedDual<scalar>>
        addCachedDualScalarConstructorToTable_;

    defineNamedTemplateTypeNameAndDebug(cachedDual<vector>, 0);
    AveragingMethod<vector>::adddictionaryConstructorToTable<cachedDual<vector>>
        addCachedDualVectorConstructorToTable_;
}


// ************************************************************************* //
