package ua.lab4.gles.engine.lighting

import kotlin.math.acos
import kotlin.math.max
import kotlin.math.pow
import org.joml.Vector3d
import org.joml.Vector3dc
import org.joml.Vector3fc

/**
 * The assignment's formulas on the CPU, in double precision: the reference the rendering tests compare
 * phong.frag against. C = F(D)·(Ka·Ca·Cp + Kd·cosθ·C·Cp + Ks·cosᵖα·C), with cosθ = max(N·L, 0),
 * cosα = max(E·R, 0) (0 when cosθ = 0), R = reflect(-L, N), F(D) = 1/(1 + kq·D²) or 1; the variant's options
 * change it as the shaders do: Blinn-Phong takes cosα = max(N·H, 0), H = normalize(L + V); ambient OUTSIDE_F leaves
 * Ka·Ca·Cp undimmed. Per-vertex shading is the same formula at the vertices (the caller interpolates).
 * The formula is written once, in the [evaluate] with a light colour (the rest call it); the tests check it
 * against the cosines written out separately (the test fixtures' SeparateFormulas) and against the shaders.
 * Returns the unclamped colour; [toByte] clamps and rounds like an RGBA8 framebuffer.
 */
public object LightingModel {
    /** F(D) = 1 / (1 + kq·D²). */
    public fun attenuation(distance: Double, kq: Double): Double = 1.0 / (1.0 + kq * distance * distance)

    /** The colour of a surface point, each channel unclamped ([evaluate]'s [PhongTerms.color]). */
    public fun shade(
        lighting: Lighting,
        point: Vector3dc,
        normal: Vector3dc,
        light: Vector3dc,
        eye: Vector3dc,
        surface: Vector3fc
    ): Vector3d = Vector3d(evaluate(lighting, point, normal, light, eye, surface, PhongTerms()).color)

    /**
     * Every quantity of the formula at [point] into [into] (returned): N, L, R, V, cosθ, cosα, cosᵖα, θ, α, D, F(D)
     * and each term, for one light at [light] of C = [Lighting.lightColor]. Terms the variant lacks are 0, F is 1
     * when it does not dim. A [light] or [eye] exactly at [point] counts as lying along the normal (D = 0 then).
     * No allocation.
     */
    @Suppress("LongParameterList")
    public fun evaluate(
        lighting: Lighting,
        point: Vector3dc,
        normal: Vector3dc,
        light: Vector3dc,
        eye: Vector3dc,
        surface: Vector3fc,
        into: PhongTerms
    ): PhongTerms =
        evaluate(lighting, point, normal, light, lighting.lightColor, eye, surface, into, withAmbient = true)

    /**
     * [lights]' shares at [point] into [into] (returned): light j's quantities in `terms[j]` ([evaluate] with its
     * own position and C_j; the ambient term only in light 0's), their sum in [ProbeReading.color]: Ka·Ca·Cp +
     * Σ_j F(D_j)·(Kd·cosθ_j·C_j·Cp + Ks·cosᵖα_j·C_j) (with one light, exactly [evaluate]). No allocation.
     */
    @Suppress("LongParameterList")
    public fun evaluateAll(
        lighting: Lighting,
        point: Vector3dc,
        normal: Vector3dc,
        lights: LightSet,
        eye: Vector3dc,
        surface: Vector3fc,
        into: ProbeReading
    ): ProbeReading = into.apply {
        count = lights.count
        color.zero()
        for (j in 0 until count) {
            val p = lights.position(j)
            lightPosition.set(p.x().toDouble(), p.y().toDouble(), p.z().toDouble())
            val withAmbient = j == 0
            evaluate(lighting, point, normal, lightPosition, lights.color(j), eye, surface, terms[j], withAmbient)
            color.add(terms[j].color)
        }
    }

    /** The colour at [point] lit by every light of [lights], unclamped ([evaluateAll]'s sum). */
    public fun shade(
        lighting: Lighting,
        point: Vector3dc,
        normal: Vector3dc,
        lights: LightSet,
        eye: Vector3dc,
        surface: Vector3fc
    ): Vector3d = Vector3d(evaluateAll(lighting, point, normal, lights, eye, surface, ProbeReading()).color)

    /**
     * One light's quantities, as [evaluate] with the light's own C = [lightColor]; without [withAmbient] the ambient
     * term is 0 (it is counted once, with light 0). With more than one light in the variant the ambient term stands
     * outside F(D), as the shader has it.
     */
    @Suppress("LongParameterList", "LongMethod")
    public fun evaluate(
        lighting: Lighting,
        point: Vector3dc,
        normal: Vector3dc,
        light: Vector3dc,
        lightColor: Vector3fc,
        eye: Vector3dc,
        surface: Vector3fc,
        into: PhongTerms,
        withAmbient: Boolean
    ): PhongTerms = into.apply {
        val v = lighting.variant
        this.point.set(point)
        this.normal.set(normal).normalize()
        toLight.set(light).sub(this.point)
        distance = toLight.length()
        // A light or an eye exactly on the point has no direction: take the normal (the limit from above), not NaN.
        if (distance > 0.0) toLight.div(distance) else toLight.set(this.normal)
        toEye.set(eye).sub(point)
        val eyeDistance = toEye.length()
        if (eyeDistance > 0.0) toEye.div(eyeDistance) else toEye.set(this.normal)
        val nDotL = this.normal.dot(toLight)
        reflected.set(this.normal).mul(2.0 * nDotL).sub(toLight) // reflect(-L, N)
        halfway.set(toLight).add(toEye)
        if (halfway.lengthSquared() > 0.0) halfway.normalize() else halfway.set(this.normal) // L = -V: no half vector
        // The highlight's cosine: V·R (Phong) or N·H (Blinn-Phong).
        val cosine = if (v.reflection == ReflectionModel.BLINN_PHONG) this.normal.dot(halfway) else toEye.dot(reflected)
        cosTheta = max(nDotL, 0.0)
        cosAlpha = if (nDotL <= 0.0) 0.0 else max(cosine, 0.0)
        thetaDegrees = Math.toDegrees(acos(nDotL.coerceIn(-1.0, 1.0)))
        alphaDegrees = Math.toDegrees(acos(cosine.coerceIn(-1.0, 1.0)))
        cosAlphaPowP = cosAlpha.pow(lighting.shininess.toDouble())
        attenuation = if (v.attenuated) attenuation(distance, lighting.attenuation.toDouble()) else 1.0
        val f = attenuation
        val c = lightColor
        val a = lighting.ambientColor
        // Where the ambient term stands, by the option's one rule (several lights put it outside F(D)).
        val outside = ModelOption.AMBIENT.drawn(v) == AmbientPlacement.OUTSIDE_F
        val ka = if (!withAmbient) {
            0.0
        } else if (outside) {
            lighting.ka.toDouble()
        } else {
            lighting.ka * f
        }
        ambient.set(ka * a.x() * surface.x(), ka * a.y() * surface.y(), ka * a.z() * surface.z())
        val kd = if (v.diffuse) lighting.kd * cosTheta * f else 0.0
        diffuse.set(kd * c.x() * surface.x(), kd * c.y() * surface.y(), kd * c.z() * surface.z())
        val ks = if (v.specular) lighting.ks * cosAlphaPowP * f else 0.0
        specular.set(ks * c.x(), ks * c.y(), ks * c.z())
        color.set(ambient).add(diffuse).add(specular)
    }

    /** An unclamped channel as an RGBA8 framebuffer stores it: clamped to [0, 1], times 255, rounded. */
    public fun toByte(channel: Double): Int = (channel.coerceIn(0.0, 1.0) * 255.0 + 0.5).toInt()
}
