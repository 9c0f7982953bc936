package ua.lab4.gles.engine.lighting

import org.joml.Vector3d

/**
 * The vector probe's numbers with every light: [terms] of light j for j < [count] (its L_j, R_j, cosines, D_j, F(D_j)
 * and its diffuse and specular shares; the ambient term, counted once, is in light 0's), and [color], their sum, the
 * colour the shader draws there. N and V are the same in every light's terms. Mutable and reused; [set] copies one
 * to hand it to another thread.
 */
public class ProbeReading {
    /** One [PhongTerms] per light (only the first [count] are filled in). */
    public val terms: Array<PhongTerms> = Array(LightingVariant.MAX_LIGHTS) { PhongTerms() }

    /** How many lights the reading has. */
    public var count: Int = 1

    /** Σ of the lights' [PhongTerms.color]: Ka·Ca·Cp + Σ_j (diffuse_j + specular_j), unclamped. */
    public val color: Vector3d = Vector3d()

    /** Scratch: the light being evaluated, in double precision (LightingModel.evaluateAll). */
    internal val lightPosition: Vector3d = Vector3d()

    /** Light 0's terms (the whole reading when there is one light). */
    public val first: PhongTerms get() = terms[0]

    /** Copies [other] into this one. */
    public fun set(other: ProbeReading): ProbeReading {
        count = other.count
        for (j in 0 until count) terms[j].set(other.terms[j])
        color.set(other.color)
        return this
    }

    /** Whether [other] has the same light count and numbers (bit for bit). */
    public fun sameAs(other: ProbeReading): Boolean {
        if (count != other.count || color != other.color) return false
        for (j in 0 until count) if (!terms[j].sameAs(other.terms[j])) return false
        return true
    }
}
