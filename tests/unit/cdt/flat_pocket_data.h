// The flat pocket of corpora anchor.off (flat_pocket_test.cpp tells its story): 8 corners and
// 12 faces, each facing inwards, of one part of a removed segment Steiner point's star. Shared
// by flat_pocket_test.cpp and ear_peeler_test.cpp.
#pragma once

namespace tetmesh::test {

inline constexpr double kFlatPocketPoints[8][3] = {
    {-0.5, 0.1875, 0.021706900000000001},
    {-0.49810100000000002, 0.209206, 0.021706900000000001},
    {-0.49246200000000001, 0.23025300000000001, 0.021706900000000001},
    {-0.098654000000000006, 0.063581349999999995, 0.22153945000000003},
    {-0.11326890611781645, 0.06177318820052724, 0.20761293521385235},
    {-0.11250269417925263, 0.063705093878734104, 0.2076320487265115},
    {-0.074901802984820742, 0.052388206212969565, 0.24964097291819839},
    {-0.085436093882183539, 0.061777111799472761, 0.23546596478614767}};
inline constexpr int kFlatPocketFaces[12][3] = {{6, 4, 0}, {4, 1, 0}, {6, 0, 7}, {7, 0, 1},
                                                {4, 5, 1}, {2, 7, 1}, {5, 3, 1}, {3, 7, 2},
                                                {3, 2, 1}, {3, 5, 4}, {7, 3, 4}, {6, 7, 4}};

}  // namespace tetmesh::test
