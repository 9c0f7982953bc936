package ua.lab4.gles.engine.render

import org.joml.Matrix3f
import org.joml.Matrix4fc
import org.joml.Vector3fc
import ua.lab4.gles.engine.gl.Gl

/**
 * Sends a uniform only when its value differs from what this program last got: a program's uniforms keep their
 * values between frames, so static cameras, lights and coefficients cost no GL call in a steady frame. One cache per
 * program per GL context (a new context builds new programs, hence new, empty caches). Each value has a [slot]
 * (0..[SLOTS]-1) chosen by the caller. Values compare bit for bit, so a NaN is sent once, not every frame. Compares
 * into preallocated arrays: no allocation. GL thread only.
 */
internal class UniformCache(private val gl: Gl) {
    private val matrices = Array(SLOTS) { FloatArray(16) }
    private val vectors = Array(SLOTS) { FloatArray(3) }
    private val scalars = FloatArray(SLOTS)

    /** Whether each slot holds what was last sent (a fresh cache has sent nothing). */
    private val matrixSent = BooleanArray(SLOTS)
    private val vectorSent = BooleanArray(SLOTS)
    private val scalarSent = BooleanArray(SLOTS)
    private val scratch = FloatArray(16)
    private val normal = Matrix3f()
    private val normal9 = FloatArray(9)

    /** [m] into the mat4 at [location]; returns true when it was sent. */
    fun matrix4(location: Int, m: Matrix4fc, slot: Int): Boolean {
        m.get(scratch)
        val last = matrices[slot]
        if (matrixSent[slot] && scratch.contentEquals(last)) return false // bitwise: NaN equals NaN
        scratch.copyInto(last)
        matrixSent[slot] = true
        gl.glUniformMatrix4fv(location, last, 0)
        return true
    }

    /** [model] into [modelLocation] and its normal matrix into [normalLocation], when the model changed. */
    fun model(modelLocation: Int, normalLocation: Int, model: Matrix4fc, slot: Int) {
        if (matrix4(
                modelLocation,
                model,
                slot
            )
        ) {
            gl.glUniformMatrix3fv(normalLocation, model.normal(normal).get(normal9), 0)
        }
    }

    /** [v] into the vec3 at [location]. */
    fun vector3(location: Int, v: Vector3fc, slot: Int) {
        val last = vectors[slot]
        if (vectorSent[slot] && same(last[0], v.x()) && same(last[1], v.y()) && same(last[2], v.z())) return
        last[0] = v.x()
        last[1] = v.y()
        last[2] = v.z()
        vectorSent[slot] = true
        gl.glUniform3f(location, v.x(), v.y(), v.z())
    }

    /** [x] into the float at [location]. */
    fun scalar(location: Int, x: Float, slot: Int) {
        if (scalarSent[slot] && same(scalars[slot], x)) return
        scalars[slot] = x
        scalarSent[slot] = true
        gl.glUniform1f(location, x)
    }

    /** Bitwise equality (as FloatArray.contentEquals): a NaN is the same NaN, not "changed" on every frame. */
    private fun same(a: Float, b: Float) = a.toRawBits() == b.toRawBits()

    companion object {
        /** Values per kind a program can cache. */
        const val SLOTS = 12 // LitProgram uses 11 vec3 (4 lights) and 5 float slots
    }
}
