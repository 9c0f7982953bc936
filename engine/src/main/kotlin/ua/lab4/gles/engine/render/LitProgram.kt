package ua.lab4.gles.engine.render

import org.joml.Matrix4fc
import org.joml.Vector3fc
import ua.lab4.gles.engine.geometry.VertexLayout
import ua.lab4.gles.engine.gl.CompiledShader
import ua.lab4.gles.engine.gl.Gl
import ua.lab4.gles.engine.gl.ShaderProgram
import ua.lab4.gles.engine.gl.ShaderSource
import ua.lab4.gles.engine.lighting.LightSet
import ua.lab4.gles.engine.lighting.Lighting
import ua.lab4.gles.engine.lighting.LightingVariant
import ua.lab4.gles.engine.lighting.ShadingRate

/**
 * A [CameraProgram] of lit.vert + phong.frag for one [LightingVariant]: per fragment the shared [vertexShader]
 * (compiled once per context), per vertex a lit.vert of the variant's own defines. Its uniforms are exactly
 * [LitUniform]'s entries the variant declares, located at link time. Per frame it sends only what changed since
 * this program last drew ([UniformCache]: camera, light, coefficients, and per object its model matrix and surface
 * colour, the assignment's vColor uniform). No allocation per draw. GL thread only.
 */
internal class LitProgram(gl: Gl, val variant: LightingVariant, highPrecision: Boolean, vertexShader: CompiledShader) :
    CameraProgram(gl, link(gl, variant, highPrecision, vertexShader)) {
    private val locations = IntArray(LitUniform.entries.size) { i ->
        val u = LitUniform.entries[i]
        if (u.declaredIn(variant)) program.uniform(u.glslName) else -1
    }

    /** Makes the program current and sends what is the same for every object of a frame, if it changed. */
    fun beginFrame(
        viewMatrix: Matrix4fc,
        projectionMatrix: Matrix4fc,
        lighting: Lighting,
        lights: LightSet,
        eye: Vector3fc
    ) {
        useCamera(viewMatrix, projectionMatrix)
        for (j in 0 until lights.count) {
            vector(LitUniform.LIGHT_POSITIONS[j], lights.position(j))
            vector(LitUniform.LIGHT_COLORS[j], lights.color(j))
        }
        vector(LitUniform.AMBIENT_COLOR, lighting.ambientColor)
        scalar(LitUniform.KA, lighting.ka)
        scalar(LitUniform.KD, lighting.kd)
        vector(LitUniform.EYE, eye)
        scalar(LitUniform.KS, lighting.ks)
        scalar(LitUniform.SHININESS, lighting.shininess)
        scalar(LitUniform.ATTENUATION, lighting.attenuation)
    }

    /** Sets one object's model matrix (and its normal matrix) and its colour, each only if it changed. */
    fun setObject(modelMatrix: Matrix4fc, surfaceColor: Vector3fc) {
        uniforms.model(model, locations[LitUniform.NORMAL_MATRIX.ordinal], modelMatrix, MODEL)
        vector(LitUniform.SURFACE_COLOR, surfaceColor)
    }

    /** [value] into [u] when the variant declares it (else nothing: no GL call). */
    private fun vector(u: LitUniform, value: Vector3fc) {
        val location = locations[u.ordinal]
        if (location >= 0) uniforms.vector3(location, value, u.slot)
    }

    private fun scalar(u: LitUniform, value: Float) {
        val location = locations[u.ordinal]
        if (location >= 0) uniforms.scalar(location, value, u.slot)
    }

    private companion object {
        /**
         * [variant]'s vertex shader + phong.frag, with every uniform this class sets: per vertex a lit.vert of the
         * variant's own defines (it evaluates the formula), else the context's [shared] one.
         */
        fun link(gl: Gl, variant: LightingVariant, highPrecision: Boolean, shared: CompiledShader): ShaderProgram {
            val defines = variant.defines(highPrecision)
            val fragment = ShaderSource.load("phong.frag", defines)
            val uniforms = CAMERA_UNIFORMS + LitUniform.namesFor(variant)
            return if (variant.shading == ShadingRate.PER_VERTEX) {
                ShaderProgram(gl, ShaderSource.load("lit.vert", defines), fragment, VertexLayout.ATTRIBUTES, uniforms)
            } else {
                ShaderProgram(gl, shared, fragment, VertexLayout.ATTRIBUTES, uniforms)
            }
        }
    }
}
