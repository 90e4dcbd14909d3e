/* The codec round trip with float physical values (firmware library); the
 * program is in can_codec_roundtrip.h. */
#define PSSM_CAN_REAL_FLOAT 1
#include "can_codec_roundtrip.h"
