/* struct can_frame <-> hal_can_frame_t. */
#include "hal_can_wire.h"

#include <string.h>

void hal_can_to_wire(const hal_can_frame_t *frame, struct can_frame *cf)
{
    memset(cf, 0, sizeof(*cf));
    canid_t id;
    if ((frame->flags & HAL_CAN_FLAG_ERR) != 0u) {
        id = (frame->id & CAN_ERR_MASK) | CAN_ERR_FLAG;
    } else if ((frame->flags & HAL_CAN_FLAG_EXT) != 0u) {
        id = (frame->id & CAN_EFF_MASK) | CAN_EFF_FLAG;
    } else {
        id = frame->id & CAN_SFF_MASK;
    }
    if ((frame->flags & HAL_CAN_FLAG_RTR) != 0u) {
        id |= CAN_RTR_FLAG;
    }
    cf->can_id = id;
    cf->len = frame->dlc;
    if ((frame->flags & HAL_CAN_FLAG_RTR) == 0u) {
        memcpy(cf->data, frame->data, frame->dlc);
    }
}

hal_status_t hal_can_from_wire(const struct can_frame *cf, hal_can_frame_t *frame)
{
    if (cf->len > CAN_MAX_DLEN) {
        return HAL_E_INVAL;
    }
    memset(frame, 0, sizeof(*frame));
    uint8_t flags = 0u;
    if ((cf->can_id & CAN_ERR_FLAG) != 0u) {
        flags |= HAL_CAN_FLAG_ERR;
        frame->id = cf->can_id & CAN_ERR_MASK;
    } else if ((cf->can_id & CAN_EFF_FLAG) != 0u) {
        flags |= HAL_CAN_FLAG_EXT;
        frame->id = cf->can_id & CAN_EFF_MASK;
    } else {
        frame->id = cf->can_id & CAN_SFF_MASK;
    }
    if ((cf->can_id & CAN_RTR_FLAG) != 0u) {
        flags |= HAL_CAN_FLAG_RTR;
    }
    frame->flags = flags;
    frame->dlc = cf->len;
    /* A remote request carries no data, whatever its dlc says. */
    if ((flags & HAL_CAN_FLAG_RTR) == 0u) {
        memcpy(frame->data, cf->data, cf->len);
    }
    return HAL_OK;
}
