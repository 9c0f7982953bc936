package ua.lab4.gles.engine.lighting

import kotlin.math.max
import kotlin.math.pow
import org.joml.Vector3d
import org.joml.Vector3dc
import org.joml.Vector3fc

/**
 * The assignment's formulas on the CPU, in double precision: the reference the rendering tests compare
 * phong.frag against. C = F(D)·(Ka·Ca·Cp + Kd·cosθ·C·Cp + Ks·cosᵖα·C), with cosθ = max(N·L, 0),
 * cosα = max(E·R, 0) (0 when cosθ = 0), R = reflect(-L, N), F(D) = 1/(1 + kq·D²) or 1.
 * Returns the unclamped colour; [toByte] clamps and rounds like an RGBA8 framebuffer.
 */
object LightingModel {
    /** cosθ between the unit [normal] and the direction from [point] to [light]; clamped at 0. */
    fun cosTheta(point: Vector3dc, normal: Vector3dc, light: Vector3dc): Double =
        max(Vector3d(light).sub(point).normalize().dot(Vector3d(normal).normalize()), 0.0)

    /** cosα between the eye direction and the light ray mirrored about [normal]; clamped at 0. */
    fun cosAlpha(point: Vector3dc, normal: Vector3dc, light: Vector3dc, eye: Vector3dc): Double {
        val n = Vector3d(normal).normalize()
        val l = Vector3d(light).sub(point).normalize()
        if (n.dot(l) <= 0.0) return 0.0
        val reflected = Vector3d(n).mul(2.0 * n.dot(l)).sub(l)
        val e = Vector3d(eye).sub(point).normalize()
        return max(e.dot(reflected), 0.0)
    }

    /** F(D) = 1 / (1 + kq·D²). */
    fun attenuation(distance: Double, kq: Double): Double = 1.0 / (1.0 + kq * distance * distance)

    /** The colour of a surface point, each channel unclamped. */
    fun shade(
        lighting: Lighting,
        point: Vector3dc,
        normal: Vector3dc,
        light: Vector3dc,
        eye: Vector3dc,
        surface: Vector3fc
    ): Vector3d {
        val v = lighting.variant
        val cosT = cosTheta(point, normal, light)
        val spec = if (v.specular) cosAlpha(point, normal, light, eye).pow(lighting.shininess.toDouble()) else 0.0
        val f = if (v.attenuated) attenuation(point.distance(light), lighting.attenuation.toDouble()) else 1.0
        val c = lighting.lightColor
        val a = lighting.ambientColor
        fun channel(cp: Float, ci: Float, ca: Float): Double {
            var sum = lighting.ka * ca.toDouble() * cp
            if (v.diffuse) sum += lighting.kd * cosT * ci * cp
            if (v.specular) sum += lighting.ks * spec * ci
            return f * sum
        }
        return Vector3d(
            channel(surface.x(), c.x(), a.x()),
            channel(surface.y(), c.y(), a.y()),
            channel(surface.z(), c.z(), a.z())
        )
    }

    /** An unclamped channel as an RGBA8 framebuffer stores it: clamped to [0, 1], times 255, rounded. */
    fun toByte(channel: Double): Int = (channel.coerceIn(0.0, 1.0) * 255.0 + 0.5).toInt()
}
