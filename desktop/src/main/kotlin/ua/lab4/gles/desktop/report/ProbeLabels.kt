package ua.lab4.gles.desktop.report

import java.awt.BasicStroke
import java.awt.Color
import java.awt.Font
import java.awt.RenderingHints
import java.awt.font.TextLayout
import java.awt.geom.AffineTransform
import java.awt.image.BufferedImage
import java.io.File
import org.joml.Vector3f
import ua.lab4.gles.desktop.screens.ScreenSpec
import ua.lab4.gles.engine.input.ScreenRay
import ua.lab4.gles.engine.lighting.PhongTerms
import ua.lab4.gles.engine.render.LightingRenderer
import ua.lab4.gles.engine.render.ProbeColors

/**
 * The probe of a composed workbench screen: its numbers ([read], the same LightingModel the frame drew with) and the
 * letters N, L, R, V drawn at the tips of its arrows in their colours ([label]); the tips are where the renderer draws
 * them: the probed point plus each unit vector times [LightingRenderer.ARROW_PER_DISTANCE] of its distance to the eye.
 */
object ProbeLabels {
    /** The probe's terms and each arrow's tip on the screen (pixels), or null when [spec] shows no probe. */
    fun read(spec: ScreenSpec): Pair<PhongTerms, Map<String, Pair<Float, Float>>>? {
        if (!spec.probing) return null
        val lab = spec.lab()
        val terms = PhongTerms()
        if (!lab.scene.probe.read(lab.scene, terms)) return null
        val origin = Vector3f(terms.point.x.toFloat(), terms.point.y.toFloat(), terms.point.z.toFloat())
        val length = origin.distance(lab.scene.camera.eye) * LightingRenderer.ARROW_PER_DISTANCE * LABEL_BEYOND_TIP
        val xy = FloatArray(2)
        val tips = linkedMapOf<String, Pair<Float, Float>>()
        if (ScreenRay().project(lab.viewProjection, Vector3f(origin), lab.width, lab.height, xy)) {
            tips[ORIGIN] = (xy[0] + spec.glRect[0]) to (xy[1] + spec.glRect[1])
        }
        for ((name, v) in listOf(
            "N" to terms.normal,
            "L" to terms.toLight,
            "R" to terms.reflected,
            "V" to terms.toEye
        )) {
            val tip = Vector3f(origin).add(Vector3f(v.x.toFloat(), v.y.toFloat(), v.z.toFloat()).mul(length))
            if (ScreenRay().project(lab.viewProjection, tip, lab.width, lab.height, xy)) {
                tips[name] = (xy[0] + spec.glRect[0]) to (xy[1] + spec.glRect[1])
            }
        }
        return terms to tips
    }

    /**
     * [read] for a composed probe screen, which must show its probe (else the figure would show unlabelled arrows
     * and no table): [FigureException] naming [json] when it holds none.
     */
    fun required(spec: ScreenSpec, json: File): Pair<PhongTerms, Map<String, Pair<Float, Float>>> = read(spec)
        ?: throw FigureException(
            "$json: the probe figure's screen holds no probe (redraw with ./lab4 report --make-screens)"
        )

    /**
     * [screen] with the letters at [tips]; [density] pixels per dp. An arrow seen end-on (R and V on the highlight
     * point at the eye) has its letter moved below-left of the probed point, off the highlight; letters that would
     * overlap are set side by side.
     */
    fun label(screen: BufferedImage, tips: Map<String, Pair<Float, Float>>, density: Float): BufferedImage {
        val out = BufferedImage(screen.width, screen.height, BufferedImage.TYPE_INT_RGB)
        val g = out.createGraphics()
        g.drawImage(screen, 0, 0, null)
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON)
        val font = Font(Font.SANS_SERIF, Font.BOLD, (LETTER_DP * density).toInt())
        val origin = tips[ORIGIN]
        val placed = mutableListOf<java.awt.geom.Rectangle2D>()
        for ((name, tip) in tips) {
            if (name == ORIGIN) continue
            val layout = TextLayout(name, font, g.fontRenderContext)
            val b = layout.bounds
            var (x, y) = tip
            if (origin != null &&
                Math.hypot((x - origin.first).toDouble(), (y - origin.second).toDouble()) < END_ON_DP * density
            ) {
                x = origin.first - END_ON_DP * density
                y = origin.second + END_ON_DP * density
            }
            var box = java.awt.geom.Rectangle2D.Double(x - b.width / 2, y - b.height / 2, b.width, b.height)
            while (placed.any { it.intersects(box) }) {
                x -= (b.width + GAP_DP * density).toFloat()
                box = java.awt.geom.Rectangle2D.Double(x - b.width / 2, y - b.height / 2, b.width, b.height)
            }
            placed += box
            val at = AffineTransform.getTranslateInstance(x - b.centerX, y - b.centerY)
            val outline = layout.getOutline(at)
            g.stroke = BasicStroke(density * 2.5f)
            g.color = Color.BLACK
            g.draw(outline)
            g.color = color(name)
            g.fill(outline)
        }
        g.dispose()
        return out
    }

    private fun color(name: String): Color {
        val c = when (name) {
            "N" -> ProbeColors.NORMAL
            "L" -> ProbeColors.TO_LIGHT
            "R" -> ProbeColors.REFLECTED
            else -> ProbeColors.TO_EYE
        }
        return Color(c.x(), c.y(), c.z())
    }

    /** Letters sit a little beyond the arrows' heads. */
    private const val LABEL_BEYOND_TIP = 1.18f
    private const val LETTER_DP = 15f
    private const val END_ON_DP = 16f
    private const val GAP_DP = 3f

    /** The key of the probed point itself in [read]'s map. */
    const val ORIGIN = "origin"
}
