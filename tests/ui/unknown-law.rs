// Law names come from the list of generated laws, with a suggestion.
#[kinodyn::derive_robot(
    "../../robots/ur5.urdf",
    ee = "tool0",
    task = position,
    control = [clik, clik_transpos, taskpriority],
)]
struct Misspelled;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", control = [all])]
struct AllInBrackets;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", control = clik)]
struct NotAList;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", control = [])]
struct Empty;

fn main() {}
