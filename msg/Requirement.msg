# A unary predicate the object of a role must satisfy.
string predicate
grab_tamp/Param[] params
