#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = tool0)]
struct Ident;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = 0)]
struct Number;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", functions = fk)]
struct NotAList;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee "tool0")]
struct NoEquals;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = )]
struct NoValue;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0" "flange")]
struct NoComma;

#[kinodyn::derive_robot(b"../../robots/ur5.urdf", ee = "tool0")]
struct BytePath;

fn main() {}
