# One executed plan step: what it did, and where its time went.
int32 step                    # index into the plan, from 0
string action
bool success
int32 attempts                # 1, or more after motion failures
float64 sim_seconds           # physics simulated for it: the robot moving (the world is paused otherwise)
float64 wall_seconds          # wall time it took
float64 motion_wall_seconds   # of those, waiting on the simulator to carry motions out; the rest
                              # is the executor choosing them (IK, OMPL, FCL) and its service calls
