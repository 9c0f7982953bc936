package ua.lab4.gles.desktop.shots

import java.util.Locale
import org.joml.Vector3dc
import ua.lab4.gles.desktop.gl.RgbaImage
import ua.lab4.gles.engine.lighting.PhongTerms
import ua.lab4.gles.engine.lighting.ProbeReading
import ua.lab4.gles.engine.lighting.ProbeText
import ua.lab4.gles.engine.render.LightingRenderer

/**
 * The `probe` object of a shot's JSON: the probed pixel ([x], [y], origin top-left), the formula's quantities there as
 * the frame drew them ([LightingRenderer.probeReading], computed by LightingModel) and the rgb read back from that
 * pixel of the saved picture (0-1). [reading] stays null when the pixel shows no surface. The top-level vectors and
 * terms are light 1's (as before there were several lights), `color` is the sum over every light (what is drawn),
 * and `lights` has each light's L, R, cosines, D, F(D) and diffuse and specular shares (the ambient is light 1's).
 */
class ProbeReport(val x: Int, val y: Int, private val hit: Boolean) {
    val pixel: List<Int> get() = listOf(x, y)
    var reading: ProbeReading? = null
        private set
    var rendered: List<Double>? = null
        private set

    /** Copies the frame's numbers and reads the pixel back from [image] (call right after the frame). */
    fun read(renderer: LightingRenderer, image: RgbaImage) {
        if (hit && renderer.probeShown) reading = ProbeReading().set(renderer.probeReading)
        rendered = (0..2).map { image.channel(x, y, it) / 255.0 }
    }

    /** The JSON object. */
    fun toMap(): Map<String, Any?> {
        val r = reading ?: return linkedMapOf("pixel" to pixel, "hit" to false, "rendered" to rendered)
        val t = r.first
        return linkedMapOf(
            "pixel" to pixel,
            "hit" to true,
            "point" to vec(t.point),
            "normal" to vec(t.normal),
            "toEye" to vec(t.toEye)
        ) + light(t) + linkedMapOf(
            "ambient" to vec(t.ambient),
            "color" to vec(r.color),
            "lights" to (0 until r.count).map { j -> light(r.terms[j]) },
            "rendered" to rendered
        )
    }

    /** One light's own quantities at the point. */
    private fun light(t: PhongTerms): Map<String, Any> = linkedMapOf(
        "toLight" to vec(t.toLight),
        "reflected" to vec(t.reflected),
        "cosTheta" to t.cosTheta,
        "cosAlpha" to t.cosAlpha,
        "cosAlphaPowP" to t.cosAlphaPowP,
        "thetaDegrees" to t.thetaDegrees,
        "alphaDegrees" to t.alphaDegrees,
        "distance" to t.distance,
        "attenuation" to t.attenuation,
        "diffuse" to vec(t.diffuse),
        "specular" to vec(t.specular)
    )

    /** The console's text: one line with one light, else a line per light and the sum ([ProbeText.lines]). */
    fun summary(): String {
        val r = reading ?: return "no surface"
        return ProbeText.lines(r).joinToString("\n  ") +
            ", rendered ${rendered?.joinToString(",") { "%.3f".format(Locale.ROOT, it) }}"
    }

    private fun vec(v: Vector3dc) = listOf(v.x(), v.y(), v.z())
}
