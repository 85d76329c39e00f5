# A functional edge of E_F: predicate(role_a, role_b) must hold.
string PER_INSTANCE=per_instance
string ALL_INSTANCES=all_instances
string role_a
string role_b
string predicate
string pairing               # PER_INSTANCE or ALL_INSTANCES
grab_tamp/Param[] params
