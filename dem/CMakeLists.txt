# dem/: the OpenMP DEM engine (issue "DEM engine"). OpenMP::OpenMP_CXX is linked on DEM
# targets only; shared/ stays free of OpenMP.
