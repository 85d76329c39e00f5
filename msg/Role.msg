# A functional role: what an object must be able to do, not which object.
string id
string[] categories          # detector labels that may fill the role
uint32 cardinality           # > 1 expands into instances id#1 .. id#n
grab_tamp/Requirement[] unary
