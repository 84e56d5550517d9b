// Each listed name that is not a DoF, or is repeated, on its literal; the
// DoFs left out on the list.
#[kinodyn::derive_robot(
    "../../robots/panda_fingers.urdf",
    ee = "panda_hand_tcp",
    joint_order = [
        "panda_joint1", "panda_joint2", "panda_joint3", "panda_jiont4", "panda_joint8",
        "panda_finger_joint2", "panda_joint1", "panda_joint6", "panda_joint7",
    ]
)]
struct Panda;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", joint_order = pinochio)]
struct Rule;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", joint_order = [])]
struct Empty;

#[kinodyn::derive_robot("../../robots/ur5.urdf", ee = "tool0", joint_order = "shoulder_pan_joint")]
struct NotAList;

fn main() {}
