package ua.lab4.gles.engine.render

import org.joml.Matrix4fc
import org.joml.Vector3fc
import ua.lab4.gles.engine.geometry.VertexLayout
import ua.lab4.gles.engine.gl.CompiledShader
import ua.lab4.gles.engine.gl.Gl
import ua.lab4.gles.engine.gl.ShaderProgram
import ua.lab4.gles.engine.gl.ShaderSource
import ua.lab4.gles.engine.lighting.Lighting
import ua.lab4.gles.engine.lighting.LightingVariant

/**
 * A [CameraProgram] of lit.vert ([vertexShader], compiled once per context and shared by every variant) +
 * phong.frag for one [LightingVariant], with every uniform location cached at link time. Per frame it sends only
 * what changed since this program last drew ([UniformCache]: camera, light, coefficients, and per object its model
 * matrix and surface colour, the assignment's vColor uniform). No allocation per draw. GL thread only.
 */
internal class LitProgram(gl: Gl, val variant: LightingVariant, highPrecision: Boolean, vertexShader: CompiledShader) :
    CameraProgram(gl, link(gl, variant, highPrecision, vertexShader)) {
    private val normalMatrix = program.uniform("uNormalMatrix")
    private val color = program.uniform("vColor")
    private val lightPos = program.uniform("vLightPos")
    private val lightColor = program.uniform("vLightColor")
    private val ambientColor = program.uniform("vAmbientColor")
    private val ka = program.uniform("uKa")
    private val kd = if (variant.diffuse) program.uniform("uKd") else -1
    private val eyePos = if (variant.specular) program.uniform("vEyePos") else -1
    private val ks = if (variant.specular) program.uniform("uKs") else -1
    private val shininess = if (variant.specular) program.uniform("uShininess") else -1
    private val attenuation = if (variant.attenuated) program.uniform("uAttenuation") else -1

    /** Makes the program current and sends what is the same for every object of a frame, if it changed. */
    fun beginFrame(
        viewMatrix: Matrix4fc,
        projectionMatrix: Matrix4fc,
        lighting: Lighting,
        light: Vector3fc,
        eye: Vector3fc
    ) {
        useCamera(viewMatrix, projectionMatrix)
        uniforms.vector3(lightPos, light, Vec3Slot.LIGHT.ordinal)
        uniforms.vector3(lightColor, lighting.lightColor, Vec3Slot.LIGHT_COLOR.ordinal)
        uniforms.vector3(ambientColor, lighting.ambientColor, Vec3Slot.AMBIENT_COLOR.ordinal)
        uniforms.scalar(ka, lighting.ka, FloatSlot.KA.ordinal)
        if (variant.diffuse) uniforms.scalar(kd, lighting.kd, FloatSlot.KD.ordinal)
        if (variant.specular) {
            uniforms.vector3(eyePos, eye, Vec3Slot.EYE.ordinal)
            uniforms.scalar(ks, lighting.ks, FloatSlot.KS.ordinal)
            uniforms.scalar(shininess, lighting.shininess, FloatSlot.SHININESS.ordinal)
        }
        if (variant.attenuated) uniforms.scalar(attenuation, lighting.attenuation, FloatSlot.ATTENUATION.ordinal)
    }

    /** Sets one object's model matrix (and its normal matrix) and its colour, each only if it changed. */
    fun setObject(modelMatrix: Matrix4fc, surfaceColor: Vector3fc) {
        uniforms.model(model, normalMatrix, modelMatrix, MODEL)
        uniforms.vector3(color, surfaceColor, Vec3Slot.SURFACE_COLOR.ordinal)
    }

    /** [UniformCache] slots per kind: a value's slot is its ordinal (the mat4 ones are [CameraProgram]'s). */
    private enum class Vec3Slot { LIGHT, LIGHT_COLOR, AMBIENT_COLOR, EYE, SURFACE_COLOR }
    private enum class FloatSlot { KA, KD, KS, SHININESS, ATTENUATION }

    private companion object {
        /** The shared [vertex] shader + phong.frag for [variant], with every uniform this class sets. */
        fun link(gl: Gl, variant: LightingVariant, highPrecision: Boolean, vertex: CompiledShader) = ShaderProgram(
            gl,
            vertex,
            ShaderSource.load("phong.frag", variant.defines(highPrecision)),
            VertexLayout.ATTRIBUTES,
            uniformNames(variant)
        )

        fun uniformNames(variant: LightingVariant) = buildList {
            addAll(CAMERA_UNIFORMS)
            addAll(listOf("uNormalMatrix", "vColor", "vLightPos", "vLightColor", "vAmbientColor", "uKa"))
            if (variant.diffuse) add("uKd")
            if (variant.specular) addAll(listOf("vEyePos", "uKs", "uShininess"))
            if (variant.attenuated) add("uAttenuation")
        }
    }
}
