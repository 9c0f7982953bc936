package ua.lab4.gles.desktop.report

import java.io.File
import ua.lab4.gles.engine.lighting.PhongTerms

/**
 * The assignment's seven control questions (TeX math between § signs, written as Word equations through
 * [InlineText]'s `$…$`), each in both languages side by side, with where the report shows its answer ([AnswerPlaces]):
 * the formula, the listing's file and line numbers (found in the sources, so they stay true when the code moves), the
 * figure. Questions 1–4 are about the model ([aboutTheModel]), 5–7 about programming it ([aboutTheCode]).
 */
object ControlQuestions {
    fun write(doc: ReportDocument, root: File, texts: ReportTexts, numbers: ReportNumbers, probe: PhongTerms? = null) {
        val places = AnswerPlaces(root, texts, numbers, probe)
        val questions = places.aboutTheModel() + places.aboutTheCode()
        doc.heading(1, texts.questionsHeading)
        questions.forEachIndexed { i, (question, answer) ->
            doc.paragraph("Question", "${i + 1}. $question")
            doc.paragraph("BodyText", answer.replace('§', '$'))
        }
    }

    /** One question and its answer, in Ukrainian and in English: the pair in the report's language. */
    private fun AnswerPlaces.ask(ukText: Pair<String, String>, enText: Pair<String, String>) =
        if (uk) ukText else enText

    /** Questions 1–4: what the reflection model is, its diffuse and specular colour, its three terms. */
    private fun AnswerPlaces.aboutTheModel() = listOf(
        ask(
            "Що таке модель відбиття світла?" to "Емпірична формула кольору точки поверхні як суми фонової, " +
                "дифузної та дзеркальної складових з ваговими коефіцієнтами §K_a, K_d, K_s$ і ослабленням " +
                "F(D), яке тут множить і фонову складову (інакше далекі куби Nine Cubes не йшли б у темряву): " +
                "формула $general; у коді – $threeTerms; $terms.",
            "What is a reflection model?" to "An empirical formula for a surface point's colour as the sum of " +
                "ambient, diffuse and specular terms weighted by §K_a, K_d, K_s$ and dimmed by F(D), which here " +
                "dims the ambient term too (else the far cubes of Nine Cubes would not fade into the dark): " +
                "formula $general; in the code $threeTerms; $terms."
        ),
        ask(
            "Як обчислюється колір об’єкта при дифузному відбитті світла?" to "За законом Ламберта: " +
                "§C\\,C_p K_d \\cos\\theta$, де $\\cos\\theta = N\\cdot L$ одиничних векторів, від’ємні значення " +
                "відкидає max(): формула $diffuseFormula; $lambert; ${fig("diffuse")}.",
            "How is an object's colour computed under diffuse reflection?" to "By Lambert's law: " +
                "§C\\,C_p K_d \\cos\\theta$ with $\\cos\\theta = N\\cdot L$ of unit vectors, negative values cut " +
                "by max(): formula $diffuseFormula; $lambert; ${fig("diffuse")}."
        ),
        ask(
            "Чим визначається колір об’єкта при дзеркальному відбитті світла?" to "Лише кольором джерела " +
                "світла C (не кольором поверхні): §C K_s \\cos^p\\alpha$, розмір відблиску задає p: формула " +
                "$specularFormula; $highlight; ${fig("specular")}.",
            "What sets an object's colour under specular reflection?" to "Only the light's colour C (not the " +
                "surface's): §C K_s \\cos^p\\alpha$, p sets the highlight's size: formula $specularFormula; " +
                "$highlight; ${fig("specular")}."
        ),
        ask(
            "Які компоненти у моделі відбиття світла?" to "Фонова (ambient) §I_a K_a$, дифузна (diffuse) " +
                "§I K_d \\cos\\theta$ і дзеркальна (specular) §I K_s \\cos^p\\alpha$; усі три разом – у режимі " +
                "Pyramid: $terms, ${fig("pyramid")}.",
            "What are the terms of the reflection model?" to "Ambient §I_a K_a$, diffuse §I K_d \\cos\\theta$ " +
                "and specular §I K_s \\cos^p\\alpha$; all three in the Pyramid mode: $terms, ${fig("pyramid")}."
        )
    )

    /** Questions 5–7: the cosine of an angle, the reflected ray, a face's normal, as the code computes them. */
    private fun AnswerPlaces.aboutTheCode() = listOf(
        ask(
            "Як запрограмувати обчислення косинуса кута між двома векторами?" to "Нормалізувати обидва " +
                "вектори й узяти скалярний добуток: $\\cos\\theta = x_S x_N + y_S y_N + z_S z_N$ (GLSL: " +
                "dot(norm, lightDir)); $cosine; значення θ і cos θ у точці показує зонд: $workbench.",
            "How do you program the cosine of the angle between two vectors?" to "Normalise both and take " +
                "the dot product: $\\cos\\theta = x_S x_N + y_S y_N + z_S z_N$ (GLSL: dot(norm, lightDir)); " +
                "$cosine; the probe shows θ and cos θ at a point: $workbench."
        ),
        ask(
            "Як знайти координати вектора напрямку променя дзеркального відбиття?" to "§R = 2(N\\cdot L)N - L$ " +
                "для одиничних N і L; у GLSL це reflect(-lightDir, norm): $reflected; вектор R (рожева " +
                "стрілка) і кут α між R і V показує зонд: $workbench$probed.",
            "How do you find the direction of the specularly reflected ray?" to "§R = 2(N\\cdot L)N - L$ for " +
                "unit N and L; in GLSL reflect(-lightDir, norm): $reflected; the probe shows R (pink arrow) " +
                "and the angle α between R and V: $workbench$probed."
        ),
        ask(
            "Як обчислити координати вектора нормалі?" to "Векторним добутком ребер грані з вершини 1 у такому " +
                "порядку: §N = (p_3 - p_1) \\times (p_2 - p_1)$ (вершини за годинниковою стрілкою, права система " +
                "координат; зворотний порядок дав би нормаль у протилежний бік): §x_N = (z_2 - z_1)(y_3 - y_1) - " +
                "(y_2 - y_1)(z_3 - z_1)$ і т. д.; $normal.",
            "How do you compute a normal's coordinates?" to "As the cross product of the face's edges from " +
                "vertex 1 in this order: §N = (p_3 - p_1) \\times (p_2 - p_1)$ (vertices clockwise, right-handed " +
                "axes; the other order gives the opposite normal): §x_N = (z_2 - z_1)(y_3 - y_1) - " +
                "(y_2 - y_1)(z_3 - z_1)$ and so on; $normal."
        )
    )
}
