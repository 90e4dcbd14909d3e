/* The codec round trip with float physical values (firmware library). */
#define PSSM_CAN_REAL_FLOAT 1
#include "test_can_codec_impl.h"
