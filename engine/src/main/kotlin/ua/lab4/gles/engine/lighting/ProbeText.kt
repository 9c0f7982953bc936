package ua.lab4.gles.engine.lighting

import java.util.Locale
import org.joml.Vector3dc

/**
 * The vector probe's numbers as text, formatted in this one place for the app's readout, the preview's console,
 * `shots`' log and the report's probe table: θ and α in degrees with one decimal, cosθ, cosᵖα and F(D) with three,
 * D and each term's rgb (before the 0-1 clamp) with two. A decimal point by default; the report's Ukrainian
 * passes `decimalComma`. The words around the numbers belong to the front end, which takes the fields by name.
 */
public object ProbeText {
    /** One light's numbers at the probe, each formatted ([fields]). */
    public class Fields internal constructor(
        public val theta: String,
        public val alpha: String,
        public val cosTheta: String,
        public val cosAlphaPowP: String,
        public val distance: String,
        public val attenuation: String,
        public val ambient: String,
        public val diffuse: String,
        public val specular: String,
        /** The light's share C: ambient + diffuse + specular (with one light, the pixel's colour). */
        public val color: String
    ) {
        /** θ, α, cosθ, cosᵖα, D, F(D): the quantities of the light's own direction and distance, in that order. */
        public val geometry: List<String> get() = listOf(theta, alpha, cosTheta, cosAlphaPowP, distance, attenuation)
    }

    /** [t]'s numbers, with a decimal comma instead of the point when [decimalComma]. */
    public fun fields(t: PhongTerms, decimalComma: Boolean = false): Fields {
        fun n(x: Double, decimals: Int) = number(x, decimals, decimalComma)
        fun rgb(v: Vector3dc) = rgb(v, decimalComma)
        return Fields(
            theta = n(t.thetaDegrees, ANGLE),
            alpha = n(t.alphaDegrees, ANGLE),
            cosTheta = n(t.cosTheta, COSINE),
            cosAlphaPowP = n(t.cosAlphaPowP, COSINE),
            distance = n(t.distance, LENGTH),
            attenuation = n(t.attenuation, COSINE),
            ambient = rgb(t.ambient),
            diffuse = rgb(t.diffuse),
            specular = rgb(t.specular),
            color = rgb(t.color)
        )
    }

    /** The numbers on one line with the theory's symbols (consoles and logs). */
    public fun line(t: PhongTerms): String = with(fields(t)) {
        "θ $theta°, α $alpha°, cosθ $cosTheta, cosᵖα $cosAlphaPowP, D $distance, F(D) $attenuation, " +
            "ambient $ambient + diffuse $diffuse + specular $specular = $color"
    }

    /**
     * A reading with several lights, a line each: light j's θ, α, cosθ, cosᵖα, D, F(D) and its diffuse and specular
     * shares ("light 1: …"; light 1's line also has the ambient term), then their sum. One light: [line].
     */
    public fun lines(r: ProbeReading): List<String> {
        if (r.count == 1) return listOf(line(r.first))
        return (0 until r.count).map { j ->
            with(fields(r.terms[j])) {
                val withAmbient = if (j == 0) "ambient $ambient + " else ""
                "light ${j + 1}: θ $theta°, α $alpha°, cosθ $cosTheta, cosᵖα $cosAlphaPowP, D $distance, " +
                    "F(D) $attenuation, ${withAmbient}diffuse $diffuse + specular $specular"
            }
        } + "C = Σ = ${rgb(r.color)}"
    }

    /** [x] with [decimals] decimals, a decimal point or, when [decimalComma], a comma. */
    public fun number(x: Double, decimals: Int, decimalComma: Boolean = false): String {
        val s = "%.${decimals}f".format(Locale.ROOT, x)
        return if (decimalComma) s.replace('.', ',') else s
    }

    /**
     * An rgb triple as the readings write it: "(0.12, 0.34, 0.56)" (two decimals, before the 0-1 clamp); with
     * [decimalComma] "(0,12; 0,34; 0,56)".
     */
    public fun rgb(v: Vector3dc, decimalComma: Boolean = false): String {
        val separator = if (decimalComma) "; " else ", "
        return listOf(v.x(), v.y(), v.z()).joinToString(separator, "(", ")") { number(it, LENGTH, decimalComma) }
    }

    /** Decimals of the angles (°), the cosines and F(D), and the lengths and colours. */
    public const val ANGLE: Int = 1
    public const val COSINE: Int = 3
    public const val LENGTH: Int = 2
}
