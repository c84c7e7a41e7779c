// The one source of tcc_pch, the target that precompiles <Eigen/Geometry> for the others
// (CMakeLists.txt, TCC_PCH); it compiles to nothing.
