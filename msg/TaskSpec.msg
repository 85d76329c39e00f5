# The task specification Psi = (G_F, Gamma, V_g, A_F, pi_R).
string goal_text
grab_tamp/Role[] roles
grab_tamp/Relation[] relations
grab_tamp/AssignmentConstraint[] constraints
grab_tamp/GoalAtom[] goals
string[] constants
string[] vocabulary
string[] region_order
