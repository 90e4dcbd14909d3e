/* The codec round trip with double physical values (rig library). */
#include "test_can_codec_impl.h"
