/// @file
/// @brief Allocation guards for the hot path (pinocchio / ProxSuite pattern).
#pragma once

#ifdef EIGEN_RUNTIME_NO_MALLOC
#define HFVC_EIGEN_MALLOC_NOT_ALLOWED() ::Eigen::internal::set_is_malloc_allowed(false)
#define HFVC_EIGEN_MALLOC_ALLOWED() ::Eigen::internal::set_is_malloc_allowed(true)
#else
#define HFVC_EIGEN_MALLOC_NOT_ALLOWED() ((void)0)
#define HFVC_EIGEN_MALLOC_ALLOWED() ((void)0)
#endif
