/*
 * The HID usages the device layer reads (HID Usage Tables 1.3: Generic
 * Desktop page 0x01, Button page 0x09, Digitizers page 0x0D). A usage is
 * written as one 32-bit value, page << 16 | id, as a 4-byte Usage item
 * carries it.
 */
#ifndef HAIR_DEVICES_HID_USAGES_H
#define HAIR_DEVICES_HID_USAGES_H

#define HID_USAGE(page, id) (((unsigned long)(page) << 16) | (unsigned long)(id))
#define HID_USAGE_PAGE_OF(u) ((unsigned)((u) >> 16))

#define HID_PAGE_GENERIC_DESKTOP 0x0001u
#define HID_PAGE_GENERIC_DEVICE 0x0006u
#define HID_PAGE_BUTTON 0x0009u
#define HID_PAGE_DIGITIZER 0x000Du
/* Wacom's vendor page: 0xFF0D00xx is digitizer usage xx, 0xFF0D01xx
 * generic desktop usage xx (the Linux wacom driver's equivalent usage) */
#define HID_PAGE_WACOM_DIGITIZER 0xFF0Du

/* Generic Desktop */
#define HID_GD_MULTI_AXIS HID_USAGE(0x01, 0x08)
#define HID_GD_X HID_USAGE(0x01, 0x30)
#define HID_GD_Y HID_USAGE(0x01, 0x31)
#define HID_GD_Z HID_USAGE(0x01, 0x32)
#define HID_GD_RX HID_USAGE(0x01, 0x33)
#define HID_GD_RY HID_USAGE(0x01, 0x34)
#define HID_GD_RZ HID_USAGE(0x01, 0x35)

/* Digitizers */
#define HID_DG_DIGITIZER HID_USAGE(0x0D, 0x01)
#define HID_DG_PEN HID_USAGE(0x0D, 0x02)
#define HID_DG_STYLUS HID_USAGE(0x0D, 0x20)
#define HID_DG_FINGER HID_USAGE(0x0D, 0x22)
#define HID_DG_TIP_PRESSURE HID_USAGE(0x0D, 0x30)
#define HID_DG_IN_RANGE HID_USAGE(0x0D, 0x32)
#define HID_DG_INVERT HID_USAGE(0x0D, 0x3C)
#define HID_DG_X_TILT HID_USAGE(0x0D, 0x3D)
#define HID_DG_Y_TILT HID_USAGE(0x0D, 0x3E)
#define HID_DG_TIP_SWITCH HID_USAGE(0x0D, 0x42)
#define HID_DG_BARREL_SWITCH HID_USAGE(0x0D, 0x44)
#define HID_DG_ERASER HID_USAGE(0x0D, 0x45)
#define HID_DG_DEVICE_MODE HID_USAGE(0x0D, 0x52)
#define HID_DG_SECONDARY_BARREL_SWITCH HID_USAGE(0x0D, 0x5A)

/* Units (HID 1.11 §6.2.2.7): the low nibble is the system, the next the
 * exponent of length (or, for the rotation systems, of angle). */
#define HID_UNIT_SI_ROTATION_RADIANS 0x12u
#define HID_UNIT_ENGLISH_ROTATION_DEGREES 0x14u

#endif
