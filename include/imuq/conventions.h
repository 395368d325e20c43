/// @file conventions.h
/// @brief Conventions shared by every imuq module (see docs/conventions.md).
///
/// - Quaternion components are stored in the order (w, x, y, z), w the scalar part.
/// - Hamilton product: i^2 = j^2 = k^2 = ijk = -1, ij = k.
/// - A quaternion q describes the orientation of the sensor frame S relative to the earth
///   frame E and maps sensor vectors to earth vectors: v_E = q (0, v_S) q*, i.e. v_E = R(q) v_S.
/// - Euler angles are Tait-Bryan ZYX (yaw about z, then pitch about the new y, then roll about
///   the new x), in radians: R = Rz(yaw) Ry(pitch) Rx(roll).
/// - Angular rate is in rad/s, expressed in the sensor frame.
/// - Rotation matrices are 3x3, row-major, and map sensor to earth like q does.
#ifndef IMUQ_CONVENTIONS_H
#define IMUQ_CONVENTIONS_H

#ifdef __cplusplus
extern "C" {
#endif

/// Earth (reference) frame an estimate is expressed in.
typedef enum imuq_earth_frame {
    IMUQ_EARTH_ENU = 0, ///< x east, y north, z up.
    IMUQ_EARTH_NED = 1, ///< x north, y east, z down.
    IMUQ_EARTH_NWU = 2  ///< x north, y west, z up.
} imuq_earth_frame_t;

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_CONVENTIONS_H */
