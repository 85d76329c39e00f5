string role
string[] semantic
string[] verified
grab_tamp/CheckRecord[] rejections
