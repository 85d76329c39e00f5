# An assignment constraint of A_F.
string DISTINCT=distinct
string MAY_SHARE=may_share
string REUSE=reuse
string SET_LEVEL=set_level
string kind
string[] roles
string predicate             # SET_LEVEL only; the first role is the support
grab_tamp/Param[] params
