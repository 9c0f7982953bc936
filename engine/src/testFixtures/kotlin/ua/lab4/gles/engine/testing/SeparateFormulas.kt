package ua.lab4.gles.engine.testing

import kotlin.math.max
import org.joml.Vector3d
import org.joml.Vector3dc

/**
 * The assignment's cosines written out one by one, each from the points (allocating, no options): what the tests
 * check `LightingModel.evaluate`, the engine's one CPU formula, against. Kept out of the engine so the formula is
 * written there once and the check stays independent of it.
 */
public object SeparateFormulas {
    /** cosθ between the unit [normal] and the direction from [point] to [light]; clamped at 0. */
    public fun cosTheta(point: Vector3dc, normal: Vector3dc, light: Vector3dc): Double =
        max(Vector3d(light).sub(point).normalize().dot(Vector3d(normal).normalize()), 0.0)

    /** cosα between the eye direction and the light ray mirrored about [normal] (Phong); 0 when the light is behind. */
    public fun cosAlpha(point: Vector3dc, normal: Vector3dc, light: Vector3dc, eye: Vector3dc): Double {
        val n = Vector3d(normal).normalize()
        val l = Vector3d(light).sub(point).normalize()
        if (n.dot(l) <= 0.0) return 0.0
        val reflected = Vector3d(n).mul(2.0 * n.dot(l)).sub(l)
        val e = Vector3d(eye).sub(point).normalize()
        return max(e.dot(reflected), 0.0)
    }
}
