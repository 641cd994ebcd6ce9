/*---------------------------------------------------------------------------*\
    proppant-harness: registers the cloudInCell averaging method for the two
    types MP-PIC averages (scalar, vector).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CloudInCell.H"

namespace Foam
{
    defineNamedTemplateTypeNameAndDebug(CloudInCell<scalar>, 0);
    AveragingMethod<scalar>::adddictionaryConstructorToTable<CloudInCell<scalar>>
        addCloudInCellScalarConstructorToTable_;

    defineNamedTemplateTypeNameAndDebug(CloudInCell<vector>, 0);
    AveragingMethod<vector>::adddictionaryConstructorToTable<CloudInCell<vector>>
        addCloudInCellVectorConstructorToTable_;
}


// ************************************************************************* //
