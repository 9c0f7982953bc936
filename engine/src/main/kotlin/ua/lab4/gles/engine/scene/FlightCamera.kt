package ua.lab4.gles.engine.scene

import kotlin.math.asin
import kotlin.math.atan2
import kotlin.math.cos
import kotlin.math.sin
import org.joml.Matrix4f
import org.joml.Vector3f
import org.joml.Vector3fc

/**
 * A camera that flies: [yaw] turns about the world's vertical axis (positive = to the right, 0 = looking along -z),
 * [pitch] tilts the nose up (positive) or down, clamped to ±[MAX_PITCH_DEGREES] so "up" stays defined, and [move]
 * flies along the current view direction (after a pitch, forward climbs or dives). Angles in degrees.
 * The basis is derived from yaw and pitch on demand, so it stays orthonormal after any number of moves.
 * Not thread-safe: GL thread only.
 */
class FlightCamera(position: Vector3fc, yawDegrees: Float = 0f, pitchDegrees: Float = 0f) : Camera {
    private val position = Vector3f(position)
    private val scratch = Vector3f()

    /** Heading in degrees, kept in [-180, 180). */
    var yaw: Float = wrap(yawDegrees)
        private set

    /** Nose angle in degrees, within ±[MAX_PITCH_DEGREES]. */
    var pitch: Float = clampPitch(pitchDegrees)
        private set

    override val eye: Vector3fc get() = position

    /** Turns right by [degrees] (left if negative). */
    fun turn(degrees: Float) {
        if (degrees.isFinite()) yaw = wrap(yaw + degrees)
    }

    /** Tilts the nose up by [degrees] (down if negative), clamped. */
    fun tilt(degrees: Float) {
        if (degrees.isFinite()) pitch = clampPitch(pitch + degrees)
    }

    /** Flies [distance] units along the view direction (back if negative). */
    fun move(distance: Float) {
        if (distance.isFinite()) position.add(forward(scratch).mul(distance))
    }

    /** Puts the camera at [eye] looking at [target]. */
    fun lookAt(eye: Vector3fc, target: Vector3fc) {
        position.set(eye)
        val d = Vector3f(target).sub(eye).normalize()
        yaw = wrap(Math.toDegrees(atan2(d.x.toDouble(), -d.z.toDouble())).toFloat())
        pitch = clampPitch(Math.toDegrees(asin(d.y.toDouble().coerceIn(-1.0, 1.0))).toFloat())
    }

    /** Sets position, yaw and pitch at once (restoring saved state); non-finite values are ignored. */
    fun set(x: Float, y: Float, z: Float, yawDegrees: Float, pitchDegrees: Float) {
        if (listOf(x, y, z, yawDegrees, pitchDegrees).all { it.isFinite() }) {
            position.set(x, y, z)
            yaw = wrap(yawDegrees)
            pitch = clampPitch(pitchDegrees)
        }
    }

    /** The unit view direction. */
    fun forward(dest: Vector3f): Vector3f {
        val y = Math.toRadians(yaw.toDouble())
        val p = Math.toRadians(pitch.toDouble())
        return dest.set((sin(y) * cos(p)).toFloat(), sin(p).toFloat(), (-cos(y) * cos(p)).toFloat())
    }

    /** The unit right direction (horizontal). */
    fun right(dest: Vector3f): Vector3f {
        val y = Math.toRadians(yaw.toDouble())
        return dest.set(cos(y).toFloat(), 0f, sin(y).toFloat())
    }

    /** The unit up direction of the camera: right × forward. */
    fun up(dest: Vector3f): Vector3f {
        val f = forward(Vector3f())
        return right(dest).cross(f)
    }

    override fun viewMatrix(dest: Matrix4f): Matrix4f {
        val f = forward(scratch)
        return dest.setLookAt(
            position.x, position.y, position.z,
            position.x + f.x, position.y + f.y, position.z + f.z,
            0f, 1f, 0f
        )
    }

    companion object {
        /** Pitch stops this short of straight up or down. */
        const val MAX_PITCH_DEGREES = 85f

        private fun clampPitch(degrees: Float) = degrees.coerceIn(-MAX_PITCH_DEGREES, MAX_PITCH_DEGREES)

        private fun wrap(degrees: Float): Float {
            val r = (degrees + 180f) % 360f
            return (if (r < 0f) r + 360f else r) - 180f
        }
    }
}
