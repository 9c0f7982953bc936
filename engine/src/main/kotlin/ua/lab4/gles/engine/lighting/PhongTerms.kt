package ua.lab4.gles.engine.lighting

import org.joml.Vector3d

/**
 * Everything the Phong formula computes at one surface point, as [LightingModel.evaluate] fills it in: the unit
 * vectors (world space) N, L (to the light), R = reflect(-L, N) and V (to the eye), the cosines, the angles in
 * DEGREES, the distance D, F(D), and each term's rgb (before the 0-1 clamp). Mutable and reused, so the renderer and
 * the probe fill one without allocating. Not thread-safe: copy it with [set] to hand it to another thread.
 */
public class PhongTerms {
    public val point: Vector3d = Vector3d()
    public val normal: Vector3d = Vector3d()
    public val toLight: Vector3d = Vector3d()
    public val reflected: Vector3d = Vector3d()
    public val toEye: Vector3d = Vector3d()

    /** H = normalize(L + V), Blinn-Phong's half vector (N when L = −V). */
    public val halfway: Vector3d = Vector3d()

    /** max(N·L, 0). */
    public var cosTheta: Double = 0.0

    /** max(V·R, 0) (Blinn-Phong: max(N·H, 0)), 0 when the light is behind the face. */
    public var cosAlpha: Double = 0.0

    /** cosᵖα. */
    public var cosAlphaPowP: Double = 0.0

    /**
     * θ = acos(N·L) and α = acos(V·R) (Blinn-Phong: acos(N·H)), degrees (unclamped angles: θ > 90° means the light
     * is behind the face).
     */
    public var thetaDegrees: Double = 0.0
    public var alphaDegrees: Double = 0.0

    /** D, the distance from the point to the light. */
    public var distance: Double = 0.0

    /** F(D) (1 when the variant does not dim). */
    public var attenuation: Double = 1.0

    /** F·Ka·Ca·Cp (no F with the ambient outside F(D)), F·Kd·cosθ·C·Cp, F·Ks·cosᵖα·C and their sum, unclamped. */
    public val ambient: Vector3d = Vector3d()
    public val diffuse: Vector3d = Vector3d()
    public val specular: Vector3d = Vector3d()
    public val color: Vector3d = Vector3d()

    /** Whether [other] holds the same vectors, distance and terms (bit for bit): the numbers a reader shows. */
    public fun sameAs(other: PhongTerms): Boolean =
        point == other.point && normal == other.normal && toLight == other.toLight && toEye == other.toEye &&
            distance == other.distance && color == other.color && diffuse == other.diffuse &&
            specular == other.specular && ambient == other.ambient

    /** Copies [other] into this one. */
    public fun set(other: PhongTerms): PhongTerms {
        point.set(other.point)
        normal.set(other.normal)
        toLight.set(other.toLight)
        reflected.set(other.reflected)
        toEye.set(other.toEye)
        halfway.set(other.halfway)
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
