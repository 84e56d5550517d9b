// The path is resolved against this file's directory; the message shows where it looked.
#[kinodyn::derive_robot("robots/missing.urdf", ee = "tool0")]
struct Robot;

fn main() {
    // The struct is still emitted: no follow-on "cannot find" error here.
    let _robot = Robot;
}
