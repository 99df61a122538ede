/* imucal status codes: one enum shared by the C and C++ APIs (common/, target/, firmware).
 *
 * Load-time statuses (imucal_status_t) say why a blob was refused. Per-sample flags
 * (IMUCAL_SAMPLE_*) are a bit set returned by the per-sample correction; a flagged sample never
 * changes runtime state, except for the advisory IMUCAL_SAMPLE_TEMP_CLIPPED alone (the sample is
 * corrected as well as the model allows and the network state advances). Values are part of the
 * outside contract: append, never renumber. */
#ifndef IMUCAL_STATUS_H
#define IMUCAL_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

typedef enum imucal_status {
  IMUCAL_OK = 0,
  IMUCAL_ERR_NULL = 1,             /* null pointer argument */
  IMUCAL_ERR_TRUNCATED = 2,        /* fewer bytes than the header or the header's sizes need */
  IMUCAL_ERR_BAD_MAGIC = 3,        /* first four bytes are not "IMUC" */
  IMUCAL_ERR_VERSION_NEWER = 4,    /* format version above what this runtime was built for */
  IMUCAL_ERR_VERSION_INVALID = 5,  /* format version 0 */
  IMUCAL_ERR_HEADER_SIZE = 6,      /* header_size field differs from the version's header size */
  IMUCAL_ERR_HEADER_CRC = 7,       /* header CRC-32 mismatch */
  IMUCAL_ERR_PAYLOAD_CRC = 8,      /* payload CRC-32 mismatch */
  IMUCAL_ERR_SIZE = 9,             /* buffer size differs from header_size + payload_size, or a
                                      section's size does not match its dimensions */
  IMUCAL_ERR_RESERVED = 10,        /* a reserved field or flag bit is non-zero */
  IMUCAL_ERR_SENSOR_ID = 11,       /* sensor id not NUL-terminated or not printable ASCII */
  IMUCAL_ERR_NON_FINITE = 12,      /* a NaN or infinity among the numbers */
  IMUCAL_ERR_SINGULAR = 13,        /* a calibration matrix M is not invertible */
  IMUCAL_ERR_CAPACITY = 14,        /* dimensions above the compiled capacity */
  IMUCAL_ERR_BAD_VALUE = 15,       /* an enum code, index or range out of its domain */
  IMUCAL_ERR_UNSUPPORTED = 16,     /* a valid feature this runtime build does not implement */
  IMUCAL_ERR_NOT_LOADED = 17,      /* correct() before a successful load() */
  IMUCAL_ERR_SENSOR_MISMATCH = 18, /* bind(): the loaded blob is for another sensor id */
  IMUCAL_ERR_ARENA = 19            /* the arena given to the runtime is smaller than the blob needs
                                      (imucal_required_bytes) */
} imucal_status_t;

/* Per-sample flags, OR-ed together. 0 means the sample was corrected normally. */
#define IMUCAL_SAMPLE_OK 0u
/* gyro input NaN/inf: gyro output set to NaN */
#define IMUCAL_SAMPLE_GYRO_NON_FINITE 0x01u
/* accel input NaN/inf: accel (and gyro, if it uses g-sensitivity) output set to NaN */
#define IMUCAL_SAMPLE_ACCEL_NON_FINITE 0x02u
/* |gyro input| reached the blob's range on an axis */
#define IMUCAL_SAMPLE_GYRO_SATURATED 0x04u
/* |accel input| reached the blob's range on an axis */
#define IMUCAL_SAMPLE_ACCEL_SATURATED 0x08u
/* temperature NaN/inf while the model uses it (a network reading temp: its outputs NaN; the
 * classical temperature terms: evaluated at T_ref, dT = 0, i.e. the base calibration) */
#define IMUCAL_SAMPLE_TEMP_NON_FINITE 0x10u
/* temperature outside the calibration's fitted range: its temperature terms held at the nearest
 * end of the range (temperature.hpp) */
#define IMUCAL_SAMPLE_TEMP_CLIPPED 0x20u
/* no calibration for this sensor (identity set by load_identity, e.g. by the slot boot when no
 * slot is usable): outputs = inputs, every sample carries this flag (PX4's behaviour) */
#define IMUCAL_SAMPLE_UNCALIBRATED 0x40u
/* no valid blob loaded: outputs are NaN */
#define IMUCAL_SAMPLE_NOT_LOADED 0x80000000u

/* A short constant English name for a status ("ok", "bad magic", ...). Never NULL. */
const char* imucal_status_name(imucal_status_t status);

#ifdef __cplusplus
}
#endif

#endif /* IMUCAL_STATUS_H */
