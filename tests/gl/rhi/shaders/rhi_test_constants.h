// Constants shared by the RHI GL tests' C++ and GLSL (valid in both languages).
#ifndef BRUME_RHI_TEST_CONSTANTS_H
#define BRUME_RHI_TEST_CONSTANTS_H
#define BRUME_PARITY_GROUP_SIZE 64
#define BRUME_PARITY_GROUPS 16
#endif
