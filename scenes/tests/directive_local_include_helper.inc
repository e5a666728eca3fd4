// helper for directive_local_include.pov
#local Private = 10;
#declare FromInclude = Private + 1;
#local Shared = 99;
#debug concat("@@in include: ", str(Shared, 0, 0), "\n")
