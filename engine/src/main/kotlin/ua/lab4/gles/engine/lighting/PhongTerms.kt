package ua.lab4.gles.engine.lighting

import org.joml.Vector3d

/**
 * Everything the Phong formula computes at one surface point, as [LightingModel.evaluate] fills it in: the unit
 * vectors (world space) N, L (to the light), R = reflect(-L, N) and V (to the eye), the cosines, the angles in
 * DEGREES, the distance D, F(D), and each term's rgb (before the 0-1 clamp). Mutable and reused, so the renderer and
 * the probe fill one without allocating. Not thread-safe: copy it with [set] to hand it to another thread.
 */
class PhongTerms {
    val point = Vector3d()
    val normal = Vector3d()
    val toLight = Vector3d()
    val reflected = Vector3d()
    val toEye = Vector3d()

    /** max(N·L, 0). */
    var cosTheta = 0.0

    /** max(V·R, 0), 0 when the light is behind the face. */
    var cosAlpha = 0.0

    /** cosᵖα. */
    var cosAlphaPowP = 0.0

    /** θ = acos(N·L) and α = acos(V·R), degrees (unclamped angles: θ > 90° means the light is behind the face). */
    var thetaDegrees = 0.0
    var alphaDegrees = 0.0

    /** D, the distance from the point to the light. */
    var distance = 0.0

    /** F(D) (1 when the variant does not dim). */
    var attenuation = 1.0

    /** F·Ka·Ca·Cp, F·Kd·cosθ·C·Cp, F·Ks·cosᵖα·C and their sum, each rgb, unclamped. */
    val ambient = Vector3d()
    val diffuse = Vector3d()
    val specular = Vector3d()
    val color = Vector3d()

    /** Copies [other] into this one. */
    fun set(other: PhongTerms): PhongTerms {
        point.set(other.point)
        normal.set(other.normal)
        toLight.set(other.toLight)
        reflected.set(other.reflected)
        toEye.set(other.toEye)
        cosTheta = other.cosTheta
        cosAlpha = other.cosAlpha
        cosAlphaPowP = other.cosAlphaPowP
        thetaDegrees = other.thetaDegrees
        alphaDegrees = other.alphaDegrees
        distance = other.distance
        attenuation = other.attenuation
        ambient.set(other.ambient)
        diffuse.set(other.diffuse)
        specular.set(other.specular)
        color.set(other.color)
        return this
    }
}
